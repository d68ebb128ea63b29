data:
  dataset: tumvi
  train:
  - room1
  - room3
  - room4
  - room5
  - room6
  test:
  - room2
  window: 8000
  max_offset: 8032
  val_start: 16032
  windows_per_sequence: 2
model:
  variant: faithful
  gyro_std_deg:
  - 0.2
  - 0.2
  - 0.2
  dropout: 0.1
  c_init_std: 0.0
  zero_output: true
  start_bias_rad_s:
  - 0.0
  - 0.0
  - 0.0
  precision: float32
loss:
  block: 16
  skip_blocks: 5
  second_scale_weight: 0.5
  dtype: float64
  long_horizons:
  - 512
  - 2048
  long_weight: 0.5
  debias: true
  through_filter: ''
  through_form: attitude
  through_prior: false
augment:
  gyro_noise_std: 8.0e-05
  acc_noise_std: 0.001
  bias_max: 0.001
optim:
  lr: 0.001
  weight_decay: 0.0001
  lr_floor: 1.0e-05
  restart_period: 100
  period_mult: 1
  decay_mask: no_bn_inputs
  ema_decay: 0.99
train:
  epochs: 100
  seed: 0
  val_every: 10
  checkpoint_every: 50
  log_every: 10
  select_on: aoe_debiased
