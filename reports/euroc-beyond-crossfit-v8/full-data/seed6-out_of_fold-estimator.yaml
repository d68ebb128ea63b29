# seed6 (network trained on every training sequence): estimator refit on the out-of-fold outputs (crossfit.score)
prior:
- -0.0010562902750823658
- 0.02263376227443563
- 0.07803038348207476
prior_cov:
- - 6.604429072533467e-07
  - 2.37415713682146e-07
  - 1.0680893993311352e-07
- - 2.37415713682146e-07
  - 2.8354611169979083e-06
  - 3.0284448562167737e-06
- - 1.0680893993311352e-07
  - 3.0284448562167737e-06
  - 4.280410218153538e-06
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
    - 7.885774222471354e-05
    - -0.0007463289267261834
    - 0.0008873169251048807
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
    - 7.885774222471354e-05
    - -0.0007463289267261834
    - 0.0008873169251048807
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
    - 7.885774222471354e-05
    - -0.0007463289267261834
    - 0.0008873169251048807
