# The thesis chain hoisted at 1e30 m/s^2: refused at the key (was exit 4 "integrator failed", then an answer of 5e31 m).
simulation:
  chain:
    - { mass: 2000 kg,  inclination: 1.57 rad, inclination_change: 0 rad,    spring: 277310 N/m }
    - { mass: 20.38 kg, inclination: 1.32 rad, inclination_change: 0.25 rad, spring: 4151 N/m }
    - { mass: 20.38 kg, inclination: 0.84 rad, inclination_change: 0.22 rad, spring: 4151 N/m }
    - { mass: 20.38 kg, inclination: 0.31 rad, inclination_change: 0.31 rad, spring: 277310 N/m }
  damping: [300 N*s/m, 300 N*s/m, 300 N*s/m, 300 N*s/m]
  friction: 0.25
  buoyancy_factor: 0.79
  gravity: 9.81 m/s^2
  block: { still_until: 10 s, accelerate_until: 13 s, acceleration: 1e30 m/s^2, end: 30 s }
  output_interval: 0.1 s
