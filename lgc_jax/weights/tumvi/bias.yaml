# The bias estimator that follows the weights 'tumvi'.
prior:
- -8.010408515613551e-05
- 0.00015370119932805567
- 3.955533260150235e-06
prior_cov:
- - 1.0910799080439678e-07
  - -3.5294019397015156e-08
  - -4.112858555505946e-08
- - -3.5294019397015156e-08
  - 1.5332055273268054e-08
  - 1.409742539934857e-08
- - -4.112858555505946e-08
  - 1.409742539934857e-08
  - 1.5664257231979398e-08
online:
  block: 100
  gyro_noise: 0.002
  bias_walk: 2.0e-06
  prior_std: 0.002
  prior_weight: 0.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 0.3
  rest_std: 0.002
  velocity_std: 0.0
  velocity_time: 0.3
  acc_noise: 0.05
  acc_bias:
  - 0.0
  - 0.0
  - 0.0
  anchor_std: 0.0
  wide_std: 0.0
  handover_odds: 5.0
  motion_noise: 0.0
  rest_gate: 0.0
  heading_trust: 1.0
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
offline:
  window: 2000
  gravity_std: 0.1
  rest_std: 0.002
  prior_std: 0.01
  prior_std_no_rest: 0.0
  prior_weight: 0.0
  iterations: 15
  tilt_samples: 200
  rest_agree: 0.0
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
  velocity_std: 0.0
  velocity_time: 0.1
  acc_noise: 0.05
  acc_bias:
  - 0.0
  - 0.0
  - 0.0
  anchor_std: 0.0
  wide_std: 0.0
  handover_odds: 5.0
  motion_noise: 0.0
  rest_gate: 0.0
  heading_trust: 1.0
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
attitude:
  block: 100
  gyro_noise: 0.002
  bias_walk: 0.0001
  prior_std: 0.002
  prior_weight: 0.0
  tilt_std: 0.05
  gravity_std: 0.3
  gravity_gate: 0.3
  rest_std: 0.002
  velocity_std: 8.0
  velocity_time: 0.3
  acc_noise: 0.05
  acc_bias:
  - 0.0
  - 0.0
  - 0.0
  anchor_std: 0.0
  wide_std: 0.0
  handover_odds: 5.0
  motion_noise: 0.0
  rest_gate: 0.0
  heading_trust: 1.0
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
attitude_bag: []
steer: tilt
composite: true
