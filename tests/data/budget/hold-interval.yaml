# fit/small.yaml (the thesis chain, 3 s) with hold_interval 1e-12 s: refused before integrating (issue 17 item 5).
name: small fit case
simulation:
  chain:
    - { mass: 2000 kg,  inclination: 1.57 rad, inclination_change: 0 rad,    spring: 277310 N/m }
    - { mass: 20.38 kg, inclination: 1.32 rad, inclination_change: 0.25 rad, spring: 4151 N/m }
    - { mass: 20.38 kg, inclination: 0.84 rad, inclination_change: 0.22 rad, spring: 4151 N/m }
    - { mass: 20.38 kg, inclination: 0.31 rad, inclination_change: 0.31 rad, spring: 277310 N/m }
  damping: 800 N*s/m
  friction: { law: resisting, mu: 0.27 }
  buoyancy_factor: 0.79
  block: { still_until: 1 s, accelerate_until: 1.5 s, acceleration: 0.2 m/s^2, end: 3 s }
  output_interval: 0.01 s
  block_motion: stepwise
  hold_interval: 1e-12 s
