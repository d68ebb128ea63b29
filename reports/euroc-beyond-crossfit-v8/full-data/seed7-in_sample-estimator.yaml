# seed7 (network trained on every training sequence): estimator refit on the training sequences (the model's in-sample output) (crossfit.score)
prior:
- -0.002565868468443887
- 0.022418658464344227
- 0.0826351408453977
prior_cov:
- - 2.777731585628192e-07
  - 3.445654199242335e-07
  - 3.174647710730296e-07
- - 3.445654199242335e-07
  - 4.49358330167446e-06
  - 4.655506735946152e-06
- - 3.174647710730296e-07
  - 4.655506735946152e-06
  - 5.062776631762685e-06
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
    - 0.0
    - 0.0
    - 0.0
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
    - 0.00018157148405699097
    - -0.0007636369152500914
    - -0.0011494262055015945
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
    - 0.0
    - 0.0
    - 0.0
