# LGC-Net on TUM-VI with the settings that produced the paper's table (SPEC.md sections 2-4).
data:
  dataset: tumvi
  train: []          # empty: the paper's split (lgc_jax/datasets/<dataset>/dataset.yaml)
  test: []
  window: 16000      # samples (80 s)
  max_offset: 32
  val_start: 16032
model:
  variant: faithful  # faithful | causal | no_lka | calibration
  gyro_std_deg: [0.2, 0.2, 0.2]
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
  lr: 1.0e-3
  weight_decay: 1.0e-2
  lr_floor: 1.0e-3   # the reference's eta_min, equal to lr here: a constant rate
  restart_period: 600
  period_mult: 2
train:
  epochs: 2000
  seed: 0
  val_every: 600
  checkpoint_every: 200
  log_every: 10
