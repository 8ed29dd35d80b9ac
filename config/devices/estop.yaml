# IDEC HW1X-BV411-R emergency stop, SIM_PARAMS.md §2.2-2.4: 50 N minimum force, latch at
# 5.5 mm, end stop at 10 mm (datasheet); the rest are estimates.
name: estop
head_dia_m: 0.040
preload_n: 10
k_n_per_m: 8000
latch_at_m: 0.0055
stop_at_m: 0.010
snap_drop: 0.6
end_stop_stiffness_n_per_m: 200000
reset_angle_deg: 60
tau_reset_nm: 0.4
twist_k_nm_rad: 0.5
