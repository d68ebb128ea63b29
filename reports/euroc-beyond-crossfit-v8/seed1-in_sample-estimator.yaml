# seed1 (fold ensemble): estimator refit on the training sequences (the model's in-sample output) (crossfit.score)
prior:
- -0.002683214998460005
- 0.022388450696149947
- 0.07704257768413265
prior_cov:
- - 1.0116168253509884e-06
  - -1.5141412501992958e-06
  - -2.7926358840430355e-06
- - -1.5141412501992958e-06
  - 2.7375752678763725e-06
  - 4.846700974559202e-06
- - -2.7926358840430355e-06
  - 4.846700974559202e-06
  - 8.832166607404059e-06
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
    - 0.0015433704671602173
    - -0.00041069702309790647
    - -0.0006164989295191237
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
    - 0.0015433704671602173
    - -0.00041069702309790647
    - -0.0006164989295191237
smoother:
  block: 100
  gyro_noise: 0.002
  bias_walk: 0.0003
  prior_std: 0.005
  prior_weight: 0.0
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
    - 0.0015433704671602173
    - -0.00041069702309790647
    - -0.0006164989295191237
