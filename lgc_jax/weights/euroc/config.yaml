data:
  dataset: euroc
  train: []
  test: []
  window: 16000
  max_offset: 32
  val_start: 16032
model:
  variant: faithful
  gyro_std_deg:
  - 1.0
  - 2.0
  - 5.0
  dropout: 0.1
  c_init_std: 0.05
loss:
  block: 16
  skip_blocks: 5
  second_scale_weight: 0.5
  dtype: float64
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
train:
  epochs: 4000
  seed: 3
  val_every: 600
  checkpoint_every: 200
  log_every: 10
