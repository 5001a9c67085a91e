# A scenario for `fleet bench trials` that names a robot no trial has.
format: fleet-scenario/1
name: unknown-robot
disturbances:
  - {at: 10, kind: delay, robot: spot_x, duration: 20}
