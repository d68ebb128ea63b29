data:
  dataset: euroc
  train:
  - MH_01_easy
  - MH_03_medium
  - MH_05_difficult
  - V1_02_medium
  - V2_01_easy
  - V2_03_difficult
  - MH_02_easy
  - V1_01_easy
  - V2_02_medium
  - V1_03_difficult
  test:
  - MH_04_difficult
  window: 16000
  max_offset: 32
  val_start: 16032
  windows_per_sequence: 1
model:
  variant: faithful
  gyro_std_deg:
  - 1.0
  - 2.0
  - 5.0
  dropout: 0.1
  c_init_std: 0.05
  precision: float32
loss:
  block: 16
  skip_blocks: 5
  second_scale_weight: 0.5
  dtype: float64
  long_horizons: []
  long_weight: 1.0
  debias: false
  through_filter: ''
  through_form: attitude
augment:
  gyro_noise_std: 8.0e-05
  acc_noise_std: 0.001
  bias_max: 0.001
optim:
  lr: 0.0008
  weight_decay: 0.001
  lr_floor: 0.001
  restart_period: 600
  period_mult: 2
  decay_mask: all
  ema_decay: 0.0
train:
  epochs: 1200
  seed: 2
  val_every: 200
  checkpoint_every: 200
  log_every: 10
  select_on: loss
