# LGC-Net on a dataset folder (lgc-jax train --dataset DIR): the EuRoC recipe (SPEC.md sections 2-4), windows fitted to the data.
data:
  dataset: ""         # set by --dataset DIR (a folder holding a dataset.yaml)
  train: []          # empty: the sequences with role train in its dataset.yaml
  test: []
  window: 0          # 0: the shortest training sequence less max_offset + 1, at most 16000
  max_offset: 32
  val_start: 0       # 0: window + max_offset; a dataset with validation sequences validates on them whole
model:
  variant: faithful  # faithful | causal | no_lka | calibration
  gyro_std_deg: [1.0, 2.0, 5.0]
  dropout: 0.1
  c_init_std: 0.05
  precision: float32  # float32 | bfloat16 (1x1 products' operands; benchmarks/bench_inference.py)
loss:
  block: 16
  skip_blocks: 5
  second_scale_weight: 0.5
  dtype: float64
augment:
  gyro_noise_std: 8.0e-5
  acc_noise_std: 1.0e-3
  bias_max: 1.0e-3
optim:
  lr: 8.0e-4
  weight_decay: 1.0e-3
  lr_floor: 1.0e-3   # the reference's eta_min, above lr: the rate only moves between 8e-4 and 1e-3
  restart_period: 600
  period_mult: 2
train:
  epochs: 1800
  seed: 0
  val_every: 600
  checkpoint_every: 200
  log_every: 10
