simulation:
  chain:
    - { mass: 2000 kg, inclination: 1.57 rad, spring: 277310 N/m }
  friction: { law: coulomb-viscus, mu: 0.25 }
  block: { end: 2 s }
