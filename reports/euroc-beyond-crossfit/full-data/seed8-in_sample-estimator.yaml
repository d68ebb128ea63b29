# seed8 (network trained on every training sequence): estimator refit on the training sequences (the model's in-sample output) (crossfit.score)
prior:
- -0.0021008121917786772
- 0.02189845258667267
- 0.07959584261961147
prior_cov:
- - 4.038398411398899e-07
  - 3.6586641770492666e-07
  - -2.1599277087387148e-07
- - 3.6586641770492666e-07
  - 3.6445991261643166e-06
  - 3.8121806962317943e-06
- - -2.1599277087387148e-07
  - 3.8121806962317943e-06
  - 5.264039842385067e-06
online:
  block: 25
  gyro_noise: 0.0005
  bias_walk: 0.0001
  prior_std: 0.002
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.02
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 1.0
  velocity_time: 0.3
  acc_noise: 0.05
  rest:
    block: 100
    gyro_std: 0.04
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.005
    offset:
    - 0.0002237352523622396
    - -0.000744621005053178
    - 0.0010428962718152662
offline:
  window: 2000
  gravity_std: 0.01
  rest_std: 0.005
  prior_std: 0.01
  prior_weight: 1.0
  iterations: 15
  tilt_samples: 200
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.6
    acc_norm: 0.1
    bias_range: 0.01
    offset:
    - 0.0
    - 0.0
    - 0.0
smoother:
  block: 100
  gyro_noise: 0.0002
  bias_walk: 2.0e-05
  prior_std: 0.002
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 1.0
  velocity_time: 1.0
  acc_noise: 0.05
  rest:
    block: 100
    gyro_std: 0.04
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.01
    offset:
    - 0.0
    - 0.0
    - 0.0
