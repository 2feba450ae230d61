# hero campaign: compound faults in the three-level deep_mine (docs/sim_world.md), HeRO (VIO + LIO
# + flow) against the single-stream baselines on the same seeds, with the distributions of
# mine_entrance_compound. The vehicle starts 20 m before the level-1 hub and explores the ring and
# the shaft drift, so the regional faults are placed in the first 60 m of the adit, the ring's
# main and west drifts and the shaft drift. Format: docs/hero_campaign.md.
name: deep_mine_compound
seed: 2027
missions: [../explore/deep_mine_campaign.yaml]
seeds: {count: 100, first: 1}
stacks:
  - {name: hero, streams: [vio, lio, flow]}
  - {name: vio_only, streams: [vio]}
  - {name: lio_only, streams: [lio]}
  - {name: flow_only, streams: [flow]}
faults:
  - kind: dust_cloud          # a blast or a passing truck: dense dust over part of the adit
    probability: 0.3
    where: {drifts: {segments: [adit, l1_main, l1_west_crosscut, l1_shaft_drift], along_m: [0, 60], height_m: 1.5}, radius_m: [4, 10],
            edge_m: [0, 3]}
    start_s: [20, 70]
    rise_s: [1, 3]
    duration_s: [5, 20]       # at the peak
    settle_s: [3, 8]
    peak_density: [0.5, 0.95]
  - kind: dust_cloud          # a blast: dense dust everywhere, VIO and LIO blind together
    probability: 0.15
    where: {mine_wide: true}
    start_s: [30, 70]
    rise_s: [1, 3]
    duration_s: [5, 15]
    settle_s: [3, 6]
    peak_density: [0.96, 0.99]
  - kind: darkness            # the lamps fail mine-wide: VIO and flow blind together
    probability: 0.15
    where: {mine_wide: true}
    start_s: [20, 60]
    duration_s: [10, 40]
    light_scale: [0, 0.1]
  - kind: featureless         # a shotcreted stretch
    probability: 0.2
    where: {drifts: {segments: [adit, l1_main, l1_west_crosscut], along_m: [0, 60]}, radius_m: [5, 12]}
    start_s: [0, 40]
    duration_s: [20, 80]
    texture_scale: [0.05, 0.3]
  - kind: sensor_dropout      # a driver or a cable: one sensor stops for a few seconds
    probability: 0.15
    sensors: [stereo_camera, lidar, range_finder]
    start_s: [20, 70]
    duration_s: [1, 5]
    rate_factor: 0
  - kind: stream_crash        # an odometry process dies and is restarted
    probability: 0.15
    streams: [vio, lio, flow]
    start_s: [20, 70]
    duration_s: [1, 3]
  - kind: imu_outage          # one companion IMU dies (the VIO's): HeRO's vote carries on
    probability: 0.1
    imus: [hero_a]
    start_s: [20, 60]
    duration_s: [5, 200]
  - kind: imu_outage          # the companion's IMU bus fails: HeRO has no IMU, the autopilot lands
    probability: 0.05
    imus: [hero_a, hero_b]
    start_s: [20, 60]
    duration_s: [0.5, 20]
