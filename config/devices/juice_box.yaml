# 1 l juice carton, full.
name: juice_box
mass_kg: 1.06
width_m: 0.07
grip_force_limit_n: 80
friction_coefficient: 0.6
