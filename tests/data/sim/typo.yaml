simulation:
  chain:
    - { mass: 2000 kg, inclination: 1.57 rad, spring: 277310 N/m }
  dampng: 300 N*s/m
  block: { still_until: 1 s, end: 2 s }
