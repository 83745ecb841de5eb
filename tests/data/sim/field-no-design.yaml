simulation:
  chain: field
  block: { still_until: 1 s, accelerate_until: 2 s, acceleration: 0.05 m/s^2, end: 5 s }
