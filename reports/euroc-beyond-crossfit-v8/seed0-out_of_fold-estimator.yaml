# seed0 (fold ensemble): estimator refit on the out-of-fold outputs (crossfit.score)
prior:
- -0.002014474632657089
- 0.021953935391830364
- 0.07903190894360464
prior_cov:
- - 2.1795332545764328e-07
  - 6.423133829752909e-07
  - -1.870651763419766e-08
- - 6.423133829752909e-07
  - 9.438287804709603e-06
  - 3.503545793043799e-06
- - -1.870651763419766e-08
  - 3.503545793043799e-06
  - 3.4355808999835874e-06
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
    - 0.00032824454765289796
    - -0.0007215069426832604
    - 0.0009619394226821389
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
    - 0.00032824454765289796
    - -0.0007215069426832604
    - 0.0009619394226821389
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
