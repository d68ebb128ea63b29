# seed2 (network trained on every training sequence): estimator refit on the out-of-fold outputs (crossfit.score)
prior:
- -0.002535122450792486
- 0.022166981949469023
- 0.07916402861516558
prior_cov:
- - 4.937205006459239e-07
  - 1.1467722974774337e-06
  - 4.082573244923126e-07
- - 1.1467722974774337e-06
  - 4.771328851395808e-06
  - 3.85209461504066e-06
- - 4.082573244923126e-07
  - 3.85209461504066e-06
  - 4.650435919548704e-06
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
    - 3.876973215861258e-06
    - -0.0006451912504190239
    - 0.0005650395873562503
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
  prior_weight: 0.5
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
