# Bias estimator for the output of runs/euroc-beyond-no_decay_mask-seed1 on euroc, chosen on the training sequences only (MH_01_easy, MH_03_medium, MH_05_difficult, V1_02_medium, V2_01_easy, V2_03_difficult),
# each scored with the prior of the others, by `python -m experiments.tune_bias --dataset euroc --start lgc_jax/configs/bias_euroc.yaml --forms online --rest-offset`; the search: runs/est7_dm_s1.md.
prior:
- -0.002743362131108309
- 0.022701867192430735
- 0.07700100978922848
prior_cov:
- - 6.468339724150025e-07
  - -1.2934079171026163e-06
  - -2.1298827324183942e-06
- - -1.2934079171026163e-06
  - 3.273155728392232e-06
  - 5.119196525856826e-06
- - -2.1298827324183942e-06
  - 5.119196525856826e-06
  - 8.280924026670008e-06
online:
  block: 50
  gyro_noise: 0.0002
  bias_walk: 2.0e-05
  prior_std: 0.0001
  prior_weight: 1.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 1.0
  rest_std: 0.002
  velocity_std: 0.5
  velocity_time: 0.1
  acc_noise: 0.05
  rest:
    block: 100
    gyro_std: 0.02
    acc_std: 0.3
    acc_norm: 0.1
    bias_range: 0.01
    offset:
    - 0.0017022492847044133
    - -0.0005314782827158405
    - -0.0003217597194109685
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
