# hero fly: the Local service in the test tunnel. After the take-off the vehicle flies on the LiDAR
# alone for its direction: wall_follow centres it in the tunnel at 1 m/s, turns it through the
# 30-degree bend and stops it before the closed end; then it hovers in place (zero velocity, no
# position) and lands level. The controller flies Velocity mode on the HeroState's velocity; the
# position the streams provide is not used by these segments. Format: docs/hero_fly.md.
name: tunnel_wall_follow
world: ../worlds/test_tunnel.yaml
seed: 1
start: {x_m: 5.0, y_m: 0.0, yaw_deg: 0}
max_duration_s: 120

resiliency:
  selection: ranked
  imu: {nominal_rate_hz: 200}
  imu_rate_output: true
stream_defaults:
  rate: {min_fraction: 0.5, window_s: 1.0, gap_periods: 3.0, recover_hold_s: 1.0}
  jump: {max_speed_m_s: 4.0, position_margin_m: 0.1, max_angular_rate_rad_s: 3.0, attitude_margin_rad: 0.1}
  reinit: {max_attempts: 5, backoff_s: 1.0, backoff_factor: 1.5, timeout_s: 10.0, probation_s: 2.0}
streams:
  - {name: vio, rank: 0, nominal_rate_hz: 20, provides: [position, attitude, velocity, angular_rate]}
  - {name: lio, rank: 1, nominal_rate_hz: 10, provides: [position, attitude, velocity, angular_rate]}
  - {name: flow, rank: 2, nominal_rate_hz: 20, provides: [velocity, height, vertical_velocity]}
emulated_streams:
  - {name: vio, kind: vio}
  - {name: lio, kind: lio}
  - {name: flow, kind: flow}

setpoints:
  - {type: takeoff, height_m: 1.5, timeout_s: 10}
  - {type: local_hover, duration_s: 3}
  # Down the tunnel, through the bend at x = 30, to the closed end at (43.0, 7.5): it ends when
  # stopped at the dead end for 1 s (or after 90 s).
  - {type: wall_follow, mode: centre, speed_m_s: 1.0, height_m: 1.5, stop_distance_m: 1.5, duration_s: 90}
  - {type: local_hover, duration_s: 3}
  - {type: attitude_land, timeout_s: 20}
