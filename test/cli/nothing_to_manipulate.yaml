# A scene with the robot alone: sim_demo refuses it (adaptive_cli_test).
dt_s: 0.002
seed: 1
base:
  pose: [0, 0, 0.5, 0]
