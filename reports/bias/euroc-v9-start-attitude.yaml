# Start of the v9 attitude-form search on euroc: the shipped estimator (v8.1) with the attitude form set to its online
# filter's settings (reports/bias/attitude-form.md).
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
    - 0.00019002440104291235
    - -0.0006503953461953425
    - 0.0013772442869549248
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
    - 0.00019002440104291235
    - -0.0006503953461953425
    - 0.0013772442869549248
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
    - 0.00019002440104291235
    - -0.0006503953461953425
    - 0.0013772442869549248
attitude:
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
    - 0.00019002440104291235
    - -0.0006503953461953425
    - 0.0013772442869549248
