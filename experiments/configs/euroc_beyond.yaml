# The "beyond" recipe on EuRoC (issue #12): the faithful network, trained to be followed by the long-memory
# bias estimator of lgc_jax/bias.py. Each change from experiments/configs/euroc.yaml is one switch:
#   optim.decay_mask / lr_floor / restart_period  training that does not collapse, a rate that decays
#   optim.ema_decay                                weights averaged over training
#   train.val_every / select_on                    selection on the metric the test scores
#   loss.long_horizons                             increments over hundreds to thousands of samples
#   loss.debias                                    blind to a constant bias: the estimator supplies it
#   data.window / max_offset / windows_per_sequence   more of the data: 2 random windows per sequence
data:
  dataset: euroc
  train: []
  test: []
  window: 8000        # 40 s; 2 windows per sequence: the paper's samples per step, at random offsets
  max_offset: 8032    # windows start anywhere in the first 16,032 samples (the tails stay for validation)
  val_start: 16032
  windows_per_sequence: 2
model:
  variant: faithful
  gyro_std_deg: [1.0, 2.0, 5.0]
  dropout: 0.1
  c_init_std: 0.05
loss:
  block: 16
  skip_blocks: 5
  second_scale_weight: 0.5
  dtype: float64
  long_horizons: [512, 2048]
  long_weight: 0.5
  debias: true
augment:
  gyro_noise_std: 8.0e-5
  acc_noise_std: 1.0e-3
  bias_max: 1.0e-3
optim:
  lr: 1.0e-3
  weight_decay: 1.0e-4
  lr_floor: 1.0e-5      # one cosine from lr to 1e-5 over the run
  restart_period: 600   # = train.epochs: no restart
  period_mult: 1
  decay_mask: no_bn_inputs
  ema_decay: 0.99
train:
  epochs: 600
  seed: 0
  val_every: 50
  checkpoint_every: 50
  log_every: 10
  select_on: aoe_debiased
