# globe_valve_tighten (docs/tasks.md): the DN40 globe valve, its handwheel facing the robot, 4 rad
# open. The robot stands 0.1 m nearer than in globe_valve.yaml (the arm's mount 0.5 m from the hub),
# where the rim grasp reaches round the wheel.
dt_s: 0.002
seed: 1
base:
  pose: [0.1, 0, 0.5, 0]
  arm_mount_m: [0.25, 0, 0.12]
  linear_compliance_m_per_n: 1.5e-4
  angular_compliance_rad_per_nm: 8.0e-4
arm:
  # Ready: the wrist camera 0.3 m in front of the hub, looking at it (inverse kinematics of that
  # camera pose).
  q_initial: [0, 0.4246, -0.0907, -0.3337, 0, 0]
sensors: {effort_noise_nm: 0.02, position_noise_rad: 0.0001, grasp_offset_m: 0.002}
valves:
  - {file: ../devices/globe_valve.yaml, hub: [0.85, 0.0, 0.9], axis: [-1, 0, 0], rotation_from_closed_rad: 4.0}
tags:
  # On a post 10 cm behind the wheel, facing the robot; 20 cm from the stem, the 89 mm rim
  # cannot hide it from views within 40° of the stem (docs/perception.md).
  - {id: 5, size_m: 0.04, position: [0.95, 0.20, 0.9], rpy: [-1.5708, 0, -1.5708], attached_to: globe_valve}
obstacles:
  # The valve's mount for the planner (SIM_PARAMS.md §2.1: the handwheel 325 mm above a
  # 110 x 50 x 280 mm base): stem, body, and the wall behind it.
  - {name: globe_valve_stem, shape: cylinder, radius_m: 0.008, length_m: 0.0355, position: [0.8773, 0, 0.9], rpy: [0, 1.5708, 0]}
  - {name: globe_valve_body, shape: box, size_m: [0.28, 0.11, 0.05], position: [1.035, 0, 0.9]}
  - {name: wall, shape: box, size_m: [0.05, 1.2, 1.2], position: [1.2, 0, 0.9]}
  # The post that holds tag 5 10 cm behind the wheel, off the wall (perception's view of it).
  - {name: tag_post, shape: box, size_m: [0.225, 0.045, 0.045], position: [1.0625, 0.20, 0.9]}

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
