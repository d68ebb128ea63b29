# seeds3-5 (ensemble of 3 such networks): estimator refit on the out-of-fold outputs (crossfit.score)
prior:
- -0.0023401725741919567
- 0.02220925372315183
- 0.07807673149854545
prior_cov:
- - 1.4014575022576656e-07
  - -7.633520505018998e-08
  - -2.750865934448507e-08
- - -7.633520505018998e-08
  - 2.9121850987535936e-06
  - 3.2667677408118206e-06
- - -2.750865934448507e-08
  - 3.2667677408118206e-06
  - 5.093489452129643e-06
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
    - -0.00016787649584530735
    - -0.0006053884069673893
    - 0.0008422146036121519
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
    - -0.00016787649584530735
    - -0.0006053884069673893
    - 0.0008422146036121519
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
    - -0.00016787649584530735
    - -0.0006053884069673893
    - 0.0008422146036121519
