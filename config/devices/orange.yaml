# A real orange, medium (USDA 131 g; 141 g for a 2-5/8" one).
name: orange
mass_kg: 0.14
width_m: 0.072
grip_force_limit_n: 30
friction_coefficient: 0.7
