# Four groceries on a table in front of the robot, and the basket beside them.
dt_s: 0.002
seed: 1
base:
  pose: [0, 0, 0.5, 0]
arm:
  q_initial: [0, 1.5, -1.0, -0.54, 0, 0]
items:
  - {file: ../devices/plastic_bottle.yaml, position: [0.62, 0.15, 0.62], on_support: true}
  - {file: ../devices/juice_box.yaml, position: [0.62, 0.05, 0.62], on_support: true}
  - {file: ../devices/orange.yaml, position: [0.62, -0.05, 0.62], on_support: true}
  - {file: ../devices/toy_banana.yaml, position: [0.62, -0.15, 0.62], on_support: true}
tags:
  # On the table under each item, facing up (z into the table).
  - {id: 10, size_m: 0.03, position: [0.62, 0.15, 0.58], rpy: [3.1416, 0, 0], attached_to: plastic_bottle}
  - {id: 11, size_m: 0.03, position: [0.62, 0.05, 0.58], rpy: [3.1416, 0, 0], attached_to: juice_box}
  - {id: 12, size_m: 0.03, position: [0.62, -0.05, 0.58], rpy: [3.1416, 0, 0], attached_to: orange}
  - {id: 13, size_m: 0.03, position: [0.62, -0.15, 0.58], rpy: [3.1416, 0, 0], attached_to: toy_banana}
basket: {position: [0.45, -0.4, 0.55], size_m: [0.3, 0.2, 0.12]}
obstacles:
  # The table the items stand on (its top at the tags' height).
  - {name: table, shape: box, size_m: [0.25, 0.5, 0.05], position: [0.625, 0, 0.555]}

# The wrist camera (SIM_PARAMS.md §1.6: the Z1's wrist RealSense; docs/perception.md). Another
# camera is an edit here: sim/include/adaptive_bt/sim/wrist_camera_params.h lists every key.
camera:
  parent: link06
  xyz: [0.175, 0, 0.05]      # the lens in link06: the mount at (0.15, 0, 0.05) + 0.025 m lens
  rpy: [0, 0, 0]
  width: 848
  height: 480
  h_fov_deg: 87
  v_fov_deg: 58
  rate_hz: 15
  processing_s: 0.03
  min_range_m: 0.105
  noise_sigma_grey: [1, 4]
  blur_sigma_px: [0.3, 1.0]
  gain: [0.7, 1.2]
  offset_grey: [-15, 15]
  gradient: [0, 0.25]
