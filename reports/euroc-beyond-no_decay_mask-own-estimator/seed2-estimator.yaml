# Bias estimator for the output of runs/euroc-beyond-no_decay_mask-seed2 on euroc, chosen on the training sequences only (MH_01_easy, MH_03_medium, MH_05_difficult, V1_02_medium, V2_01_easy, V2_03_difficult),
# each scored with the prior of the others, by `python -m experiments.tune_bias --dataset euroc --start lgc_jax/configs/bias_euroc.yaml --forms online --rest-offset`; the search: runs/est7_dm_s2.md.
prior:
- -0.002670280365121126
- 0.02156171181447192
- 0.07950852325121088
prior_cov:
- - 3.8566937932765173e-07
  - 4.4838288284327977e-07
  - 2.549339343813348e-07
- - 4.4838288284327977e-07
  - 2.702232556312462e-06
  - 3.7140204358185956e-06
- - 2.549339343813348e-07
  - 3.7140204358185956e-06
  - 5.710550937738028e-06
online:
  block: 25
  gyro_noise: 0.0002
  bias_walk: 0.0001
  prior_std: 0.002
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.02
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 1.0
  velocity_time: 0.1
  acc_noise: 0.05
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.01
    offset:
    - 9.856544313993592e-05
    - -0.0005015838142067158
    - 0.0007741400433262611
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
