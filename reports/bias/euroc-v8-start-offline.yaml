# Where the v8 search of the offline fit starts (reports/bias/fewer-settings.md): the shipped v7 estimator of euroc
# with its offline settings at the defaults (bias.OfflineConfig()), as the nested runs started.
prior:
- -0.0022973707864116393
- 0.022120807783499372
- 0.07832375334426496
prior_cov:
- - 2.784193154797596e-07
  - 2.1952453357888347e-07
  - -9.4674275415225e-08
- - 2.1952453357888347e-07
  - 3.537246217363216e-06
  - 3.7983665971985087e-06
- - -9.4674275415225e-08
  - 3.7983665971985087e-06
  - 4.747554984610308e-06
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
    - 0.0003105906408314703
    - -0.0007767748285369072
    - 0.0012813042242146092
offline:
  window: 2000
  gravity_std: 0.01
  rest_std: 0.002
  prior_std: 0.01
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
