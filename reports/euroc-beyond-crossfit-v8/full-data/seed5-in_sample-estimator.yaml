# seed5 (network trained on every training sequence): estimator refit on the training sequences (the model's in-sample output) (crossfit.score)
prior:
- -0.0012025776603196553
- 0.020555867553274595
- 0.07988364426838686
prior_cov:
- - 2.2773470069848345e-07
  - 1.8476319058459474e-07
  - -3.552189045597374e-08
- - 1.8476319058459474e-07
  - 3.2115912582416396e-06
  - 3.343358631541419e-06
- - -3.552189045597374e-08
  - 3.343358631541419e-06
  - 4.831990057430314e-06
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
    - 1.001877740824457e-05
    - -0.00011900348755511034
    - 0.0013153003976998506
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
    - 1.001877740824457e-05
    - -0.00011900348755511034
    - 0.0013153003976998506
smoother:
  block: 100
  gyro_noise: 0.002
  bias_walk: 0.0003
  prior_std: 0.005
  prior_weight: 0.5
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
    - 1.001877740824457e-05
    - -0.00011900348755511034
    - 0.0013153003976998506
