# Bias estimator for the output of runs/euroc-beyond-no_decay_mask-seed0 on euroc, chosen on the training sequences only (MH_01_easy, MH_03_medium, MH_05_difficult, V1_02_medium, V2_01_easy, V2_03_difficult),
# each scored with the prior of the others, by `python -m experiments.tune_bias --dataset euroc --start reports/bias/euroc-v6.yaml --forms online`; the search: runs/est7n_dm_s0.md.
prior:
- -0.0020260028924083476
- 0.02164854089773614
- 0.07940438836285367
prior_cov:
- - 2.1060476815892927e-07
  - 1.7623131981044579e-07
  - -9.718092346585164e-08
- - 1.7623131981044579e-07
  - 4.009266161451561e-06
  - 3.679793205861362e-06
- - -9.718092346585164e-08
  - 3.679793205861362e-06
  - 4.4814652078455725e-06
online:
  block: 25
  gyro_noise: 0.005
  bias_walk: 0.0001
  prior_std: 0.002
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.02
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 1.0
  velocity_time: 10.0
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
