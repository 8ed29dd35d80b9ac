# estop_press's default scene: the e-stop on a panel in front of the robot, its head facing the robot.
# The head 1.1 m above the ground (a usual height for a machine's control panel), 0.48 m above
# the arm's base: pressing pushes the tool straight back at the arm, and with the Z1's elbow
# (joint3 bends one way only) the push's reaction adds to gravity on joint3 the lower the button
# is. At the 0.9 m of config/scenes/estop.yaml the 54 N at the latch need 15.1 N·m on joint3
# (statics of the press pose: gravity plus Jᵀ of the push), past its 15 N·m safe limit; here
# 6.5 N·m. This height was chosen for that, and is said so in docs/tasks.md.
# The arm starts in the Z1's "forward" pose; the trees' Setup moves it to view the e-stop.
dt_s: 0.002
seed: 1
base:
  pose: [0, 0, 0.5, 0]
estops:
  - {file: ../devices/estop.yaml, cap: [0.8, 0.0, 1.1], axis_out: [-1, 0, 0], latched: false}
tags:
  # Beside the e-stop on a stand-off from the panel, facing the robot.
  - {id: 20, size_m: 0.04, position: [0.85, 0.08, 1.1], rpy: [-1.5708, 0, -1.5708], attached_to: estop}
obstacles:
  # The e-stop's housing (60 x 60 x 50 mm, SIM_PARAMS.md §2.1) behind its head, and the panel.
  - {name: estop_housing, shape: box, size_m: [0.05, 0.06, 0.06], position: [0.85, 0, 1.1]}
  - {name: panel, shape: box, size_m: [0.05, 1.0, 1.0], position: [0.9, 0, 1.1]}
  # The stand-off that holds tag 20 2.5 cm in front of the panel.
  - {name: tag_standoff, shape: box, size_m: [0.025, 0.045, 0.045], position: [0.8625, 0.08, 1.1]}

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
