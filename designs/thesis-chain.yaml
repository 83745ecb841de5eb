# The dynamic test case of the thesis (chapter 6.2, Tables 6-8): four blocks
# (the 2000 kg bottom block and three 20.38 kg pieces of 2-7/8 in drillpipe)
# joined by two wirelines and two lab springs, pulled out through the bend.
# The block profile uses a = 0.001 m/s^2 (the text's 55.5 mm travel and
# 0.003 m/s; the listing's 0.005 m/s^2 contradicts them, see doc/validation.md).
#
#   bendrig simulate designs/thesis-chain.yaml -o hkl.csv
#   bendrig simulate designs/thesis-chain.yaml --format json
name: thesis dynamic test case (Tables 6-8)
simulation:
  chain:                     # deepest block first
    - { mass: 2000 kg,  inclination: 1.57 rad, inclination_change: 0 rad,    spring: 277310 N/m }
    - { mass: 20.38 kg, inclination: 1.32 rad, inclination_change: 0.25 rad, spring: 4151 N/m }
    - { mass: 20.38 kg, inclination: 0.84 rad, inclination_change: 0.22 rad, spring: 4151 N/m }
    - { mass: 20.38 kg, inclination: 0.31 rad, inclination_change: 0.31 rad, spring: 277310 N/m }
  damping: 300 N*s/m         # or a list, one per block
  friction: { law: resisting, mu: 0.25 }
  buoyancy_factor: 0.79
  gravity: 9.81 m/s^2
  block: { still_until: 10 s, accelerate_until: 13 s, acceleration: 0.001 m/s^2, end: 30 s }
  block_motion: stepwise     # or continuous (default)
  output_interval: 0.1 s
