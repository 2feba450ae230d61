# hero campaign: a short base mission for the campaign tests (tests/apps/test_campaign*.cpp):
# mine_entrance_campaign with a 25 s exploration budget (home reserve 10 s) and a 1 s end hold,
# so a run takes a few seconds of wall time: wait for Global, take off, explore a little, fly
# home, land (SUCCESS in calm air). With an 18 s budget seed 2 could not fly home: "goal ... is in
# collision (or too close to unknown space)", the space around home having been seen from closer
# than map_min_range_m only; the tree landed away from home, FAILURE. Formats:
# docs/hero_explore.md, docs/hero_campaign.md.
name: mine_entrance_short
world: ../worlds/mine_entrance.yaml
tree: ../../trees/mine_exploration.xml
seed: 1
start: {x_m: 60.0, y_m: 2.5, yaw_deg: 0}
max_duration_s: 90
end_hold_s: 1
exploration: {max_duration_s: 25, home_reserve_s: 10, cruise_speed_m_s: 0.7}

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
  - {name: flow, kind: flow, reinit: {auto: true}}
