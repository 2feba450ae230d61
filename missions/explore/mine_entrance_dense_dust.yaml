# hero explore: dense dust at 60 s in the mine_entrance adit, with all three streams. A blast fills
# the adit with dust twice as dense as mine_entrance_dust's: the VIO and the LIO (its returns end
# in the dust) fail together and HeRO keeps only what the downward optical flow and the range
# finder give — velocities and height, from the floor 1.5 m below through the flow camera's own
# light. The mission tree asks for a re-init, follows the tunnel on the LiDAR's corridor estimate
# and 3 s after losing Global lands on attitude; the flow's velocity tracks the motion throughout,
# so the position frame holds, the map and home are kept. On the floor it spends one recovery and
# lets the dust settle; once Global has held for 5 s it takes off, explores on and flies home.
# Format: docs/hero_explore.md.
name: mine_entrance_dense_dust
world: ../worlds/mine_entrance.yaml
tree: ../../trees/mine_exploration.xml
seed: 1
start: {x_m: 60.0, y_m: 2.5, yaw_deg: 0}
max_duration_s: 400
exploration: {max_duration_s: 150, home_reserve_s: 20, cruise_speed_m_s: 0.7}

resiliency:
  selection: ranked
  imu: {nominal_rate_hz: 200}
  imu_rate_output: true
stream_defaults:
  rate: {min_fraction: 0.5, window_s: 1.0, gap_periods: 3.0, recover_hold_s: 1.0}
  jump: {max_speed_m_s: 4.0, position_margin_m: 0.1, max_angular_rate_rad_s: 3.0, attitude_margin_rad: 0.1}
  reinit: {max_attempts: 6, backoff_s: 1.0, backoff_factor: 1.5, timeout_s: 20.0, probation_s: 2.0}
streams:
  - {name: vio, rank: 0, nominal_rate_hz: 20, provides: [position, attitude, velocity, angular_rate]}
  - {name: lio, rank: 1, nominal_rate_hz: 10, provides: [position, attitude, velocity, angular_rate]}
  - {name: flow, rank: 2, nominal_rate_hz: 20, provides: [velocity, height, vertical_velocity]}
emulated_streams:
  - {name: vio, kind: vio}
  - {name: lio, kind: lio}
  # The flow camera looks at the floor 1.5 m below through its own light: the haze that blinds the
  # forward camera and ends the LiDAR's returns leaves it enough contrast.
  - {name: flow, kind: flow, failure: {dust_clear: 0.97, dust_opaque: 1.0}, reinit: {auto: true}}

environment:
  dust_clouds:
    - name: blast              # mine-wide: no region
      start_s: 60
      rise_s: 2
      hold_s: 12
      settle_s: 5
      peak_density: 0.96
