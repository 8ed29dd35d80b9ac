# 500 ml PET water bottle, full (SIM_PARAMS.md §2.5).
name: plastic_bottle
mass_kg: 0.51
width_m: 0.065
grip_force_limit_n: 60
friction_coefficient: 0.5
