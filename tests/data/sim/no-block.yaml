simulation:
  chain:
    - { mass: 2000 kg, inclination: 1.57 rad, spring: 277310 N/m }
