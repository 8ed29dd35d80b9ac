# The e-stop on a panel in front of the robot, its head facing the robot.
dt_s: 0.002
seed: 1
base:
  pose: [0, 0, 0.5, 0]
estops:
  - {file: ../devices/estop.yaml, cap: [0.8, 0.0, 0.9], axis_out: [-1, 0, 0], latched: false}
tags:
  # Beside the e-stop on a stand-off from the panel, facing the robot.
  - {id: 20, size_m: 0.04, position: [0.85, 0.08, 0.9], rpy: [-1.5708, 0, -1.5708], attached_to: estop}
obstacles:
  # The e-stop's housing (60 x 60 x 50 mm, SIM_PARAMS.md §2.1) behind its head, and the panel.
  - {name: estop_housing, shape: box, size_m: [0.05, 0.06, 0.06], position: [0.85, 0, 0.9]}
  - {name: panel, shape: box, size_m: [0.05, 1.0, 1.0], position: [0.9, 0, 0.9]}
  # The stand-off that holds tag 20 2.5 cm in front of the panel.
  - {name: tag_standoff, shape: box, size_m: [0.025, 0.045, 0.045], position: [0.8625, 0.08, 0.9]}
