# hero replay: EuRoC V1_01_easy, the ten VISLAM real-time runs re-expressed as a mixed set of
# heterogeneous algorithms would publish them (the `derive:` of each stream, docs/replay.md):
#   run1 run3 run5 run7 run9  the pose of cam0 (T_BS of mav0/cam0/sensor.yaml), not of the body
#   run6                      a world frame rotated 110 deg about x (not gravity-aligned)
#   run2                      an irregular 5-12 Hz with a 0.6 s hole every 10 s
#   run8                      every 40th line written twice (duplicated timestamps)
#   run4                      written as EuRoC CSV with ns stamps; run9 as TUM with ns stamps
# Nothing is declared: HeRO must name the frame mismatches and the tilt itself. The same set
# with the declarations is v1_01_easy_mixed.yaml.
# Paths are relative to data_dir (itself relative to this file); --data-dir or HERO_DATA_DIR override it.
# (cam0's sensor.yaml ships with V1_01 only; the VI-sensor and its extrinsics are the same in V1_02.)
data_dir: ../../../shared/data
ground_truth: euroc/V1_01_easy/groundtruth.tum
imu: euroc/V1_01_easy/mav0/imu0/data.csv
replay:
  reinit_delay_s: 0.5
  pose_sigma_m: 0.02
  pose_sigma_rad: 0.01
resiliency:
  selection: ranked
  consistency: {window_s: 2.0, period_s: 0.1, gate_probability: 0.999}
  imu: {nominal_rate_hz: 200}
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
    file: euroc/V1_01_easy/estimates/vislam_realtime_run0.tum
  - name: run1
    rank: 1
    file: euroc/V1_01_easy/estimates/vislam_realtime_run1.tum
    derive: {publish_sensor: {euroc_sensor_yaml: euroc/V1_01_easy/mav0/cam0/sensor.yaml}}
  - name: run2
    rank: 2
    file: euroc/V1_01_easy/estimates/vislam_realtime_run2.tum
    derive: {irregular_rate: {min_hz: 5, max_hz: 12, hole_every_s: 10, hole_s: 0.6, seed: 2}}
    nominal_rate_hz: 8
    rate: {min_fraction: 0.25, window_s: 2.0, gap_periods: 8.0, recover_hold_s: 1.0}
  - name: run3
    rank: 3
    file: euroc/V1_01_easy/estimates/vislam_realtime_run3.tum
    derive: {publish_sensor: {euroc_sensor_yaml: euroc/V1_01_easy/mav0/cam0/sensor.yaml}}
  - name: run4
    rank: 4
    file: euroc/V1_01_easy/estimates/vislam_realtime_run4.tum
    derive: {write_as: {format: euroc_csv}}
  - name: run5
    rank: 5
    file: euroc/V1_01_easy/estimates/vislam_realtime_run5.tum
    derive: {publish_sensor: {euroc_sensor_yaml: euroc/V1_01_easy/mav0/cam0/sensor.yaml}}
  - name: run6
    rank: 6
    file: euroc/V1_01_easy/estimates/vislam_realtime_run6.tum
    derive: {world_rotation: {axis: [1, 0, 0], angle_deg: 110}}
  - name: run7
    rank: 7
    file: euroc/V1_01_easy/estimates/vislam_realtime_run7.tum
    derive: {publish_sensor: {euroc_sensor_yaml: euroc/V1_01_easy/mav0/cam0/sensor.yaml}}
  - name: run8
    rank: 8
    file: euroc/V1_01_easy/estimates/vislam_realtime_run8.tum
    derive: {duplicate_every: 40}
  - name: run9
    rank: 9
    file: euroc/V1_01_easy/estimates/vislam_realtime_run9.tum
    derive: {publish_sensor: {euroc_sensor_yaml: euroc/V1_01_easy/mav0/cam0/sensor.yaml}, write_as: {format: tum, time_unit: ns}}
