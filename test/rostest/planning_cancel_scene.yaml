# The planning nodelet's cancel test: the robot of the needle valve's scene and a plate with a
# 5 cm square hole that the forearm's tube (4 cm) passes through at the goal
# q = [-1.2, 1.0, -1.0, 0, 0, 0], while the elbow and the wrist (6.5 cm) cannot: the goal is
# collision-free but no path reaches it, so RRTConnect plans until its budget ends or it is
# cancelled. (The plate is 1 cm thick, perpendicular to the tube at its middle, link03 +0.128 x,
# +0.055 z, at that goal.)
dt_s: 0.002
seed: 1
base:
  pose: [0, 0, 0.5, 0]
  arm_mount_m: [0.25, 0, 0.12]
arm:
  q_initial: [0, 1.5, -1.0, -0.54, 0, 0]
obstacles:
  - {name: cage_top, shape: box, size_m: [0.0100, 0.3000, 0.1250], position: [0.2279, 0.0570, 1.1605], rpy: [0, 0, -1.2]}
  - {name: cage_bottom, shape: box, size_m: [0.0100, 0.3000, 0.1250], position: [0.2279, 0.0570, 0.9855], rpy: [0, 0, -1.2]}
  - {name: cage_left, shape: box, size_m: [0.0100, 0.1250, 0.0500], position: [0.3094, 0.0887, 1.0730], rpy: [0, 0, -1.2]}
  - {name: cage_right, shape: box, size_m: [0.0100, 0.1250, 0.0500], position: [0.1463, 0.0252, 1.0730], rpy: [0, 0, -1.2]}
