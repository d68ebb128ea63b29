# The bias estimator that follows the weights 'euroc'.
prior:
- -0.0020283623037387643
- 0.021527841088182093
- 0.07928907243695611
online:
  block: 100
  gyro_noise: 0.0005
  bias_walk: 0.0001
  prior_std: 0.002
  tilt_std: 0.05
  gravity_std: 0.02
  gravity_gate: 1.0
  rest_std: 0.002
  rest:
    block: 100
    gyro_std: 0.04
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
offline:
  window: 2000
  gravity_std: 0.01
  rest_std: 0.005
  prior_std: 0.01
  iterations: 15
  tilt_samples: 200
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.6
    acc_norm: 0.1
    bias_range: 0.005
