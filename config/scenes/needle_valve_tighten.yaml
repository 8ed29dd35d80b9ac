# needle_valve_tighten (docs/tasks.md): the needle valve on a wall in front of the robot, its stem
# pointing back at the robot, 6 rad open. The robot's base stands 0.82 m from the wall (the arm's
# mount 0.5 m from the hub, 0.1 m nearer than in needle_valve.yaml), where both of the paper's grasps
# reach it: head-on, and from the side, which needs the wrist outside the T-bar's end
# (docs/tasks.md, "The high-torque side grasp").
dt_s: 0.002
seed: 1
base:
  pose: [0.1, 0, 0.5, 0]
  arm_mount_m: [0.25, 0, 0.12]
  linear_compliance_m_per_n: 1.5e-4
  angular_compliance_rad_per_nm: 8.0e-4
arm:
  # Ready: the robot has walked up with the wrist camera 0.3 m in front of the valve, looking
  # at its hub (found by inverse kinematics of that camera pose), where perception is accurate.
  q_initial: [0, 0.4338, -0.3086, -0.1253, 0, 0]
sensors: {effort_noise_nm: 0.02, position_noise_rad: 0.0001, grasp_offset_m: 0.002}
valves:
  - file: ../devices/needle_valve.yaml
    hub: [0.85, 0.0, 0.95]
    axis: [-1, 0, 0]
    rotation_from_closed_rad: 6.0
    rotation_known: false
tags:
  # Marks the valve for perception: on the wall beside it (the T-bar stands 71 mm off the wall,
  # SIM_PARAMS §2.1), facing the robot (its z into the wall: rpy -90°, 0, -90°); its x axis
  # (the robot's right) is the handle's direction at angle 0. 12 cm from the stem, the T-bar
  # cannot hide it from views within 40° of the stem (docs/perception.md).
  - {id: 3, size_m: 0.04, position: [0.92, 0.12, 0.95], rpy: [-1.5708, 0, -1.5708], attached_to: needle_valve}
obstacles:
  # The valve's mount for the planner (SIM_PARAMS.md §2.1: the handle 71 mm above a 65 x 50 x 30 mm
  # base): stem, body, and the wall behind it.
  - {name: needle_valve_stem, shape: cylinder, radius_m: 0.005, length_m: 0.035, position: [0.8737, 0, 0.95], rpy: [0, 1.5708, 0]}
  - {name: needle_valve_body, shape: box, size_m: [0.03, 0.065, 0.05], position: [0.906, 0, 0.95]}
  - {name: wall, shape: box, size_m: [0.05, 1.2, 1.2], position: [0.946, 0, 0.95]}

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
