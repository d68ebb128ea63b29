# seed8 (fold ensemble): estimator refit on the training sequences (the model's in-sample output) (crossfit.score)
prior:
- -0.0021746843812297367
- 0.022463165268078858
- 0.07968285923551009
prior_cov:
- - 3.6565891436495345e-07
  - 3.745632105302661e-07
  - -2.0654240123180025e-07
- - 3.745632105302661e-07
  - 3.990712904881106e-06
  - 3.938202398169505e-06
- - -2.0654240123180025e-07
  - 3.938202398169505e-06
  - 5.0854878505734485e-06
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
    - 0.0
    - 0.0
    - 0.0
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
  prior_weight: 0.5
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
    - 0.0
    - 0.0
    - 0.0
