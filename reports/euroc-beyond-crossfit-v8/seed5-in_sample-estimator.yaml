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
    - -9.219027312349932e-05
    - -0.00011689746385955095
    - 0.00102154647956938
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
    - -9.219027312349932e-05
    - -0.00011689746385955095
    - 0.00102154647956938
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
    - -9.219027312349932e-05
    - -0.00011689746385955095
    - 0.00102154647956938
