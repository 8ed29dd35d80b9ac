# A plastic toy banana (mass unverified: 20-60 g).
name: toy_banana
mass_kg: 0.04
width_m: 0.035
grip_force_limit_n: 40
friction_coefficient: 0.5
