# A three-level mine behind a hillside portal, about 1 km of drifts. Format: docs/sim_world.md.
#
# Level 1 (floor z = -4): an 80 m adit declines from the portal to the hub l1_hub, where four
# drifts cross: the adit, a ring of four drifts round a 100 x 60 m pillar (l1_hub - l1_east -
# l1_ne - l1_nw - l1_hub, the loop), and a 40 m drift south to the shaft. Two headings end blind
# off the ring's far corners (north of l1_ne, west of l1_nw).
# Ramp: from l1_east a 5 m wide ramp declines at about 1:7 (122 m, two bends) to level 2.
# Level 2 (z = -20): from the ramp foot l2_east a drift runs west to l2_mid, where a heading ends
# blind to the south, and on to the shaft's level-2 station.
# Shaft: a 6 m round shaft at (80, -40) from level 3 (z = -36) to 2 m above the level-1 roof, with
# stations (junctions inside it) on levels 1 and 2, so the ring, the ramp, level 2 and the shaft
# make a second loop across the levels.
# Level 3 (z = -36): from the shaft foot a rougher drift runs south-west to l3_hub: a blind
# heading south, and a drift west into a 24 x 16 x 8 m pump chamber (its floor flush with the
# drift's).
# No free volume lies above another (the levels step down sideways and the shaft is one free
# column), so floorHeightAt is the floor of the drift the vehicle is in (tests/sim/world).
name: deep_mine
seed: 20191104
resolution_m: 0.1
defaults:
  width_m: 4.5
  height_m: 4.0
  roughness: {amplitude_m: 0.15, wavelength_m: 3.0}
junctions:
  - {name: portal, at: [0, 0, 0]}
  - {name: l1_hub, at: [80, 0, -4], radius_m: 3.0}
  - {name: l1_east, at: [180, 0, -4], radius_m: 3.0}
  - {name: l1_ne, at: [180, 60, -4]}
  - {name: l1_nw, at: [80, 60, -4]}
  - {name: shaft_l1, at: [80, -40, -4]}
  - {name: l2_east, at: [180, -110, -20], radius_m: 3.0}
  - {name: l2_mid, at: [130, -110, -20]}
  - {name: shaft_l2, at: [80, -40, -20]}
  - {name: shaft_foot, at: [80, -40, -36], radius_m: 3.0, height_m: 38.0}  # the shaft
  - {name: l3_hub, at: [40, -70, -36]}
segments:
  - name: adit
    points: [portal, [40, 2, -2], l1_hub]
    width_m: [5.0, 4.5, 4.5]
    height_m: [4.5, 4.0, 4.0]
  - name: l1_main
    points: [l1_hub, [130, -3, -4], l1_east]
  - name: l1_east_crosscut
    points: [l1_east, l1_ne]
  - name: l1_back
    points: [l1_ne, [130, 63, -4], l1_nw]
  - name: l1_west_crosscut
    points: [l1_nw, l1_hub]
  - name: l1_north_heading  # dead end
    points: [l1_ne, [185, 100, -4]]
    width_m: 4.0
  - name: l1_west_heading  # dead end
    points: [l1_nw, [40, 70, -4]]
    width_m: 4.0
  - name: l1_shaft_drift
    points: [l1_hub, shaft_l1]
  - name: ramp
    points: [l1_east, [195, -15, -7], [195, -95, -18.4], l2_east]
    width_m: 5.0
    height_m: 4.5
  - name: l2_main
    points: [l2_east, l2_mid]
    width_m: 4.0
  - name: l2_shaft_drift
    points: [l2_mid, [100, -70, -20], shaft_l2]
    width_m: 4.0
  - name: l2_south_heading  # dead end
    points: [l2_mid, [130, -160, -20]]
    width_m: 3.5
    height_m: 3.5
  - name: l3_shaft_drift
    points: [shaft_foot, l3_hub]
    width_m: 4.0
    roughness: {amplitude_m: 0.25, wavelength_m: 2.0}
  - name: l3_south_heading  # dead end
    points: [l3_hub, [40, -130, -36]]
    width_m: 3.5
    height_m: 3.5
    roughness: {amplitude_m: 0.25, wavelength_m: 2.0}
  - name: l3_chamber_drift  # ends inside the chamber
    points: [l3_hub, [5, -80, -36], [-4, -80, -36]]
    width_m: 4.0
    roughness: {amplitude_m: 0.25, wavelength_m: 2.0}
chambers:
  - {name: pump_chamber, shape: box, center: [-12, -80, -32], size_m: [24, 16, 8]}
outside:
  portal: portal
  min: [-40, -40, -5]
  max: [0, 40, 20]
  ground_z_m: 0
