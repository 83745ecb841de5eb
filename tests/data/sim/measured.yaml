# The thesis chain driven by a measured block position (tests/data/sim/bpos.csv).
simulation:
  chain:
    - { mass: 2000 kg,  inclination: 1.57 rad, inclination_change: 0 rad,    spring: 277310 N/m }
    - { mass: 20.38 kg, inclination: 1.32 rad, inclination_change: 0.25 rad, spring: 4151 N/m }
    - { mass: 20.38 kg, inclination: 0.84 rad, inclination_change: 0.22 rad, spring: 4151 N/m }
    - { mass: 20.38 kg, inclination: 0.31 rad, inclination_change: 0.31 rad, spring: 277310 N/m }
  damping: 300 N*s/m
  friction: { law: resisting, mu: 0.25 }
  buoyancy_factor: 0.79
  block: { file: bpos.csv }
