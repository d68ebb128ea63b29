# The bias estimator that follows the weights 'tumvi'.
prior:
- -0.0002027608041687912
- 0.00011208443929988041
- 0.00015192970344183698
prior_cov:
- - 2.0997263615997416e-07
  - 5.606508254405549e-10
  - 4.692709548982964e-09
- - 5.606508254405549e-10
  - 4.3181088041937263e-10
  - -3.1187678996743954e-09
- - 4.692709548982964e-09
  - -3.1187678996743954e-09
  - 2.289063386498384e-08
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
  velocity_std: 1.0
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
  prior_weight: 1.0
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
  prior_weight: 0.5
  tilt_std: 0.05
  gravity_std: 0.3
  gravity_gate: 0.3
  rest_std: 0.002
  velocity_std: 1.0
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
  velocity_std: 1.0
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
