# seed5 (fold ensemble): estimator refit on the training sequences (the model's in-sample output) (crossfit.score)
prior:
- -0.0013484963005305232
- 0.02073443649076608
- 0.07953567349186651
prior_cov:
- - 2.4008804802220353e-07
  - 2.3435043142727826e-07
  - 1.7195206284588873e-07
- - 2.3435043142727826e-07
  - 2.691820713862498e-06
  - 3.2696192646344586e-06
- - 1.7195206284588873e-07
  - 3.2696192646344586e-06
  - 5.721025152011938e-06
online:
  block: 25
  gyro_noise: 0.0005
  bias_walk: 0.0001
  prior_std: 0.002
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.02
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 1.0
  velocity_time: 0.3
  acc_noise: 0.05
  rest:
    block: 100
    gyro_std: 0.04
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 3.7381763809092506e-05
    - -0.0003026454847486805
    - 0.0008651145235248093
offline:
  window: 2000
  gravity_std: 0.01
  rest_std: 0.005
  prior_std: 0.01
  prior_weight: 1.0
  iterations: 15
  tilt_samples: 200
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.6
    acc_norm: 0.1
    bias_range: 0.01
    offset:
    - 0.0
    - 0.0
    - 0.0
smoother:
  block: 100
  gyro_noise: 0.0002
  bias_walk: 2.0e-05
  prior_std: 0.002
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 1.0
  velocity_time: 1.0
  acc_noise: 0.05
  rest:
    block: 100
    gyro_std: 0.04
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.01
    offset:
    - 0.0
    - 0.0
    - 0.0
