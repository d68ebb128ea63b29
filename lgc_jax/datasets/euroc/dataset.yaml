# EuRoC MAV: the paper's split (SPEC.md section 4); validation is the tail of each training sequence.
# Copy this file beside your own <sequence>.npz files (python -m experiments.download writes them) to use
# them as a dataset folder: lgc-jax dataset check FOLDER; lgc-jax train --dataset FOLDER.
name: euroc
imu: ADIS16448 (EuRoC MAV, Vicon / Leica ground truth)
rate_hz: 200.0
rate_tolerance: 0.02
format: npz
asl:  # the official download's layout (python -m experiments.download --from)
  imu_csv: mav0/imu0/data.csv
  gt_csv: mav0/state_groundtruth_estimate0/data.csv
sequences:  # the paper's order: training, then test
  MH_01_easy: {role: train, samples: 36381}
  MH_03_medium: {role: train, samples: 26302}
  MH_05_difficult: {role: train, samples: 22212}
  V1_02_medium: {role: train, samples: 16701}
  V2_01_easy: {role: train, samples: 22401}
  V2_03_difficult: {role: train, samples: 22970}
  MH_02_easy: {role: test, samples: 29992}
  MH_04_difficult: {role: test, samples: 19753}
  V1_01_easy: {role: test, samples: 28712}
  V2_02_medium: {role: test, samples: 23091}
  V1_03_difficult: {role: test, samples: 20932}
