# seed8 (network trained on every training sequence): estimator refit on the out-of-fold outputs (crossfit.score)
prior:
- -0.0022121503593189105
- 0.022573344568927456
- 0.07969580984485133
prior_cov:
- - 2.539044832522031e-07
  - 4.877744122868254e-07
  - -2.6648061727765544e-07
- - 4.877744122868254e-07
  - 4.829002185149208e-06
  - 3.3880032170229454e-06
- - -2.6648061727765544e-07
  - 3.3880032170229454e-06
  - 5.452362311918594e-06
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
    - 6.543269623215562e-05
    - -0.0006421500723888182
    - 0.0011614407244927502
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
    - 6.543269623215562e-05
    - -0.0006421500723888182
    - 0.0011614407244927502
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
