# The thesis chain with the eq. (9) stochastic friction term, seeded.
simulation:
  chain:
    - { mass: 2000 kg,  inclination: 1.57 rad, inclination_change: 0 rad,    spring: 277310 N/m }
    - { mass: 20.38 kg, inclination: 1.32 rad, inclination_change: 0.25 rad, spring: 4151 N/m }
    - { mass: 20.38 kg, inclination: 0.84 rad, inclination_change: 0.22 rad, spring: 4151 N/m }
    - { mass: 20.38 kg, inclination: 0.31 rad, inclination_change: 0.31 rad, spring: 277310 N/m }
  damping: 300 N*s/m
  friction:
    law: coulomb
    mu: 0.25
    k_tanh: 10000
    stochastic: { amplitude: 0.02, frequency: 20 Hz, seed: 42 }
  buoyancy_factor: 0.79
  block: { still_until: 1 s, accelerate_until: 4 s, acceleration: 0.001 m/s^2, end: 8 s }
