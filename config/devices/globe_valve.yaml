# Dikkan DN40 PN16 globe valve (handwheel 178 mm, the authors' model), SIM_PARAMS.md §2.3.
name: globe_valve
handle: handwheel
handle_radius_m: 0.089
turns: 3.3
tau_run_nm: 2.0
k_break: 1.4
seat_contact_deg: 45
tau_tight_nm: 10.0
k_unseat: 1.2
damping_nm_s: 0.02
wall_stiffness_nm_rad: 800
handle_width_m: 0.016       # rim and spoke width seen from the front (an estimate; the rim is 19 mm thick)
spokes: 3                   # an estimate: the authors' mesh was not inspected
