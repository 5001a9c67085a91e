# Spot-RGB stops at POI 2 mid-reading and comes back online while Spot-IR, held up on its way,
# is still driving there: the place was free while Spot-RGB was offline, so Spot-RGB makes way.
format: fleet-scenario/1
name: back-online-at-a-poi
disturbances:
  - {at: 40, kind: robot_offline, robot: spot_rgb, duration: 30}
  - {at: 52, kind: delay, robot: spot_ir, duration: 30}
