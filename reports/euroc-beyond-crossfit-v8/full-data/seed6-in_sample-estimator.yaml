# seed6 (network trained on every training sequence): estimator refit on the training sequences (the model's in-sample output) (crossfit.score)
prior:
- -0.0008758154453777173
- 0.022807128558374395
- 0.07788949795070282
prior_cov:
- - 3.7619669267510025e-07
  - 3.922708560065806e-07
  - 1.889504642914785e-07
- - 3.922708560065806e-07
  - 3.1169038967549803e-06
  - 3.889885707143777e-06
- - 1.889504642914785e-07
  - 3.889885707143777e-06
  - 5.480933353700251e-06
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
    - -0.0001861795549885582
    - -0.0005024792364986495
    - 0.0006946000925779234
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
    - -0.0001861795549885582
    - -0.0005024792364986495
    - 0.0006946000925779234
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
    - -0.0001861795549885582
    - -0.0005024792364986495
    - 0.0006946000925779234
