simulation:
  chain:
    - { mass: 2000 kg, inclination: 1.57 rad, spring: 277310 N/m }
    - { mass: 20 kg, inclination: 1.2 rad, inclination_change: 0.2 rad, spring: 4151 N/m }
  damping: [300 N*s/m]
  block: { end: 2 s }
