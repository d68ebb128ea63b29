# seed5 (network trained on every training sequence): estimator refit on the out-of-fold outputs (crossfit.score)
prior:
- -0.001313927147160137
- 0.020717160278804728
- 0.07957870200093216
prior_cov:
- - 3.1736829594561085e-07
  - 4.205337490649407e-08
  - 6.958495858678769e-07
- - 4.205337490649407e-08
  - 2.3536537494444617e-06
  - 1.7176022989907297e-06
- - 6.958495858678769e-07
  - 1.7176022989907297e-06
  - 8.990956134764464e-06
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
    - -0.00012778661875811613
    - -0.00031476564464579204
    - 0.0009159841930539564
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
    - -0.00012778661875811613
    - -0.00031476564464579204
    - 0.0009159841930539564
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
    - -0.00012778661875811613
    - -0.00031476564464579204
    - 0.0009159841930539564
