# seed1 (network trained on every training sequence): estimator refit on the training sequences (the model's in-sample output) (crossfit.score)
prior:
- -0.002855479090873281
- 0.02274174495739024
- 0.07701504346876602
prior_cov:
- - 6.754435273647993e-07
  - -1.313683271982735e-06
  - -2.1782566449604064e-06
- - -1.313683271982735e-06
  - 3.206494063587879e-06
  - 5.048144788937062e-06
- - -2.1782566449604064e-06
  - 5.048144788937062e-06
  - 8.199778565578699e-06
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
    - 0.0016729206492535357
    - -0.0005001857914069928
    - -0.00031920169846223295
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
    - 0.0016729206492535357
    - -0.0005001857914069928
    - -0.00031920169846223295
smoother:
  block: 100
  gyro_noise: 0.002
  bias_walk: 0.0003
  prior_std: 0.005
  prior_weight: 0.0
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
    - 0.0016729206492535357
    - -0.0005001857914069928
    - -0.00031920169846223295
