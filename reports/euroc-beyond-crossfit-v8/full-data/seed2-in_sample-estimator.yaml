# seed2 (network trained on every training sequence): estimator refit on the training sequences (the model's in-sample output) (crossfit.score)
prior:
- -0.0027567209740512817
- 0.021678821182366758
- 0.0793121777949215
prior_cov:
- - 4.0041658901792835e-07
  - 4.843508298887729e-07
  - 2.1835594857207027e-07
- - 4.843508298887729e-07
  - 2.8722992538059567e-06
  - 3.770834805217437e-06
- - 2.1835594857207027e-07
  - 3.770834805217437e-06
  - 5.6954306756811984e-06
online:
  block: 100
  gyro_noise: 0.002
  bias_walk: 0.0001
  prior_std: 0.005
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 0.0
  velocity_time: 2.0
  acc_noise: 0.05
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 1.3151163171361424e-05
    - -0.00043780863690039547
    - 0.0008637612694102603
offline:
  window: 2000
  gravity_std: 0.01
  rest_std: 0.002
  prior_std: 0.03
  prior_std_no_rest: 0.001
  prior_weight: 1.0
  iterations: 15
  tilt_samples: 200
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 0.0
    - 0.0
    - 0.0
smoother:
  block: 100
  gyro_noise: 0.002
  bias_walk: 0.0003
  prior_std: 0.005
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 2.0
  velocity_time: 3.0
  acc_noise: 0.05
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 1.3151163171361424e-05
    - -0.00043780863690039547
    - 0.0008637612694102603
