# Bias estimator v10 for the raw gyro on tumvi, chosen on the training sequences only (room1, room3, room5), each
# scored with the prior of the others. v8 is v6 (reports/bias/tumvi-v6.yaml) with the offline fit searched over fewer
# settings, the search space chosen by the nested score (every training sequence scored with what a search on the
# other two chose; reports/bias/fewer-settings.md): prior_std, gravity_std (nested 1.866 against 2.452 for the full
# space), 2 sweeps from the defaults (`python -m experiments.tune_bias --dataset tumvi --forms offline --settings
# prior_std bias_walk gravity_std --start reports/bias/tumvi-v8-start-offline.yaml`; trace reports/bias/tumvi-v8.md).
# The online filter and the smoother stay v6's: the full space had the lowest nested score for both.
# v9.1 adds the attitude form steered to the filter's tilt only (steer: tilt; reports/bias/attitude-form.md):
# prior_std bias_walk gravity_std searched from the online filter's settings (nested 0.917, against 1.089 for v9's
# steering to the whole attitude and 1.183 for five settings; `tune_bias --dataset tumvi --forms attitude --settings
# prior_std bias_walk gravity_std --start reports/bias/tumvi-v9.1-start-tilt.yaml`; trace reports/bias/tumvi-v9.1-attitude.md).
# Its other forms are v8's.
# v10 adds the composite form (offline; reports/bias/composite.md): the smoother's heading (v6's smoother) with the
# attitude form's tilt (v9.1's), no new search. Its nested mean, 1.183 (the composite of what the searches chose on the
# other training sequences), is below every offline form's (smoother 1.499 as quoted, 1.810 recomputed; fit 1.866),
# so the rule adopted it; `python reports/bias/composite-nested.py tumvi`. Its other forms are v9.1's, to the digit.
prior:
- -0.0002027608041687912
- 0.00011208443929988041
- 0.00015192970344183698
prior_cov:
- - 2.0997263615997416e-07
  - 5.606508254405549e-10
  - 4.692709548982964e-09
- - 5.606508254405549e-10
  - 4.3181088041937263e-10
  - -3.1187678996743954e-09
- - 4.692709548982964e-09
  - -3.1187678996743954e-09
  - 2.289063386498384e-08
online:
  block: 100
  gyro_noise: 0.002
  bias_walk: 2.0e-06
  prior_std: 0.002
  prior_weight: 0.0
  tilt_std: 0.05
  gravity_std: 0.05
  gravity_gate: 0.3
  rest_std: 0.002
  velocity_std: 1.0
  velocity_time: 0.3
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
offline:
  window: 2000
  gravity_std: 0.1
  rest_std: 0.002
  prior_std: 0.01
  prior_std_no_rest: 0.0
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
    - 0.0
    - 0.0
    - 0.0
smoother:
  block: 200
  gyro_noise: 0.002
  bias_walk: 0.0001
  prior_std: 0.002
  prior_weight: 0.5
  tilt_std: 0.05
  gravity_std: 0.3
  gravity_gate: 0.3
  rest_std: 0.002
  velocity_std: 1.0
  velocity_time: 0.1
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
attitude:
  block: 100
  gyro_noise: 0.002
  bias_walk: 0.0001
  prior_std: 0.002
  prior_weight: 0.0
  tilt_std: 0.05
  gravity_std: 0.3
  gravity_gate: 0.3
  rest_std: 0.002
  velocity_std: 1.0
  velocity_time: 0.3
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
steer: tilt
composite: true
