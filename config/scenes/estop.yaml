# The e-stop on a panel in front of the robot, its head facing the robot.
dt_s: 0.002
seed: 1
base:
  pose: [0, 0, 0.5, 0]
estops:
  - {file: ../devices/estop.yaml, cap: [0.8, 0.0, 0.9], axis_out: [-1, 0, 0], latched: false}
tags:
  # On the panel beside the station, facing the robot.
  - {id: 20, size_m: 0.04, position: [0.85, 0.08, 0.9], rpy: [-1.5708, 0, -1.5708], attached_to: estop}
