# Tameson NLS-012 needle valve (G1/2", stainless, PTFE), SIM_PARAMS.md §2.3-2.4. Every torque
# here is an engineering estimate: the datasheet was not found.
name: needle_valve
handle: T_bar
handle_radius_m: 0.0275     # half the 55 mm T-bar (the authors' model)
turns: 5
tau_run_nm: 0.15
k_break: 1.5
seat_contact_deg: 30
tau_tight_nm: 2.0
k_unseat: 1.2
damping_nm_s: 0.01
wall_stiffness_nm_rad: 500
stiffness_scale: 1
handle_width_m: 0.0126      # the T-bar's diameter (the authors' model, SIM_PARAMS.md §2.1)
