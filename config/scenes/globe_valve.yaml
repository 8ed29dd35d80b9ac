# The DN40 globe valve, its handwheel facing the robot.
dt_s: 0.002
seed: 1
base:
  pose: [0, 0, 0.5, 0]
valves:
  - {file: ../devices/globe_valve.yaml, hub: [0.85, 0.0, 0.9], axis: [-1, 0, 0], rotation_from_closed_rad: 4.0}
tags:
  # On the wall 10 cm behind the wheel, facing the robot; 20 cm from the stem, the 89 mm rim
  # cannot hide it from views within 40° of the stem (docs/perception.md).
  - {id: 5, size_m: 0.04, position: [0.95, 0.20, 0.9], rpy: [-1.5708, 0, -1.5708], attached_to: globe_valve}
