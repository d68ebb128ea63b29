# seed1 (fold ensemble): estimator refit on the out-of-fold outputs (crossfit.score)
prior:
- -0.0030507223459488877
- 0.022297792362333823
- 0.07761243328966923
prior_cov:
- - 2.364980747423558e-06
  - -1.833242079143754e-06
  - -5.6372686885222036e-06
- - -1.833242079143754e-06
  - 2.2714865772075994e-06
  - 5.120116187336146e-06
- - -5.6372686885222036e-06
  - 5.120116187336146e-06
  - 1.4510162817844044e-05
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
    - 0.0019073134908235779
    - -0.00040196754108559493
    - -0.0011951812497184692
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
    - 0.0019073134908235779
    - -0.00040196754108559493
    - -0.0011951812497184692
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
