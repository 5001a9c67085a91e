# Spot-IR stops at POI 1 while it works there: nobody else may stand at the POI meanwhile.
format: fleet-scenario/1
name: ir-offline-at-poi-1
disturbances:
  - {at: 20, kind: robot_offline, robot: spot_ir, duration: 60}
