# The bias estimator that follows the weights 'tumvi-faithful'.
prior:
- -5.395964105815742e-05
- 0.00021248178976871154
- -0.0001278366122118246
prior_cov:
- - 1.3841446407100042e-07
  - -6.581906650302224e-08
  - -1.461712488360723e-07
- - -6.581906650302224e-08
  - 4.911467059718649e-08
  - 4.1966799106338634e-08
- - -1.461712488360723e-07
  - 4.1966799106338634e-08
  - 1.9693585340934e-07
online:
  block: 200
  gyro_noise: 0.002
  bias_walk: 2.0e-05
  prior_std: 0.001
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.1
  gravity_gate: 0.3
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
offline:
  window: 1000
  gravity_std: 0.03
  rest_std: 0.002
  prior_std: 0.002
  prior_weight: 1.0
  iterations: 15
  tilt_samples: 200
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
smoother:
  block: 200
  gyro_noise: 0.002
  bias_walk: 0.0001
  prior_std: 0.002
  prior_weight: 0.0
  tilt_std: 0.05
  gravity_std: 0.3
  gravity_gate: 0.3
  rest_std: 0.002
  velocity_std: 1.0
  velocity_time: 0.1
  acc_noise: 0.05
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
