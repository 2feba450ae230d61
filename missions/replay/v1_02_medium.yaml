# hero replay: EuRoC V1_02_medium, the ten VISLAM real-time runs as redundant streams.
# Paths are relative to data_dir (itself relative to this file); --data-dir or HERO_DATA_DIR override it.
data_dir: ../../../shared/data
ground_truth: euroc/V1_02_medium/groundtruth.tum
# (V1_02_medium ships no IMU file in shared/data)
replay:
  reinit_delay_s: 0.5      # a replayed stream restarts this long after a request
  pose_sigma_m: 0.02       # covariance attached to the TUM poses, which carry none
  pose_sigma_rad: 0.01
resiliency:
  selection: ranked
  consistency: {window_s: 2.0, period_s: 0.1, gate_probability: 0.999}
stream_defaults:
  nominal_rate_hz: 20
  provides: [position, attitude]
  rate: {min_fraction: 0.5, window_s: 1.0, gap_periods: 2.5, recover_hold_s: 1.0}
  jump: {max_speed_m_s: 4.0, position_margin_m: 0.05, max_angular_rate_rad_s: 3.0, attitude_margin_rad: 0.05}
  divergence: {max_position_cov_trace_m2: 0.5, max_trace_growth_m2_s: 0.3}
  consistency: {increment_sigma_m: 0.075, increment_sigma_per_m: 0.0, increment_sigma_rad: 0.02}
  reinit: {max_attempts: 3, backoff_s: 0.5, backoff_factor: 2.0, timeout_s: 5.0, probation_s: 2.0}
streams:
  - name: run0
    rank: 0
    file: euroc/V1_02_medium/estimates/vislam_realtime_run0.tum
  - name: run1
    rank: 1
    file: euroc/V1_02_medium/estimates/vislam_realtime_run1.tum
  - name: run2
    rank: 2
    file: euroc/V1_02_medium/estimates/vislam_realtime_run2.tum
  - name: run3
    rank: 3
    file: euroc/V1_02_medium/estimates/vislam_realtime_run3.tum
  - name: run4
    rank: 4
    file: euroc/V1_02_medium/estimates/vislam_realtime_run4.tum
  - name: run5
    rank: 5
    file: euroc/V1_02_medium/estimates/vislam_realtime_run5.tum
  - name: run6
    rank: 6
    file: euroc/V1_02_medium/estimates/vislam_realtime_run6.tum
  - name: run7
    rank: 7
    file: euroc/V1_02_medium/estimates/vislam_realtime_run7.tum
  - name: run8
    rank: 8
    file: euroc/V1_02_medium/estimates/vislam_realtime_run8.tum
  - name: run9
    rank: 9
    file: euroc/V1_02_medium/estimates/vislam_realtime_run9.tum
