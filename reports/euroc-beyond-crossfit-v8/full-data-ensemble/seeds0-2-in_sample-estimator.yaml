# seeds0-2 (ensemble of 3 such networks): estimator refit on the training sequences (the model's in-sample output) (crossfit.score)
prior:
- -0.0025470082789572045
- 0.021982528188218775
- 0.07853858639457185
prior_cov:
- - 2.388488622601493e-07
  - -2.14367539494011e-07
  - -5.648114063451364e-07
- - -2.14367539494011e-07
  - 3.282117745880511e-06
  - 4.177816350542277e-06
- - -5.648114063451364e-07
  - 4.177816350542277e-06
  - 5.959598991152809e-06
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
    - 0.0006917083374810068
    - -0.000382657203888499
    - 0.0003848324007828206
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
    - 0.0006917083374810068
    - -0.000382657203888499
    - 0.0003848324007828206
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
    - 0.0006917083374810068
    - -0.000382657203888499
    - 0.0003848324007828206
