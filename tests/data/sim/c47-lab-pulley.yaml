# The C-47 lab chain (sim/c47-lab.yaml) with its counterweight over a movable pulley
# (mechanical advantage 2, one sheave of efficiency 0.95), simulated frictionless and
# undamped over a ramp, so the hookload has a closed form (tests/cli/simulate-lab-pulley.sh).
name: Gullfaks C-47 build-up, 10 m bent pipe

survey: { file: ../../../designs/c47-buildup-survey.csv }

section: { from: 740.5 m, to: 1408.5 m }

below:
  - { length: 1829.5 m, inclination: 63.3 deg }
  - { length: 1099.6 m, inclination: 91.5 deg }

field:
  # A uniform 2-3/8 in string, as in thesis Table 5 / Appendix D.  A mixed
  # string is a list, bottom first: [{pipe: .., length: ..}, ...].
  string: 2-3/8 DP 4.85
  # The "using X DP in experiment" blocks of Appendix D.
  candidates: [2-3/8 DP 4.85, 2-7/8 DP 6.85, 3-1/2 DP 9.50, 4 DP 11.85, 4-1/2 DP 13.75]
  friction: 0.25
  # Fitted from Appendix D's forces (doc/validation.md, "The mud": Bf g = 8.68247
  # N/kg at g = 9.81, about 0.90 sg mud); the thesis does not state it.
  buoyancy_factor: 0.88506
  youngs_modulus: 220000 MPa
  gravity: 9.81 m/s^2
  trip: { distance: 30 m, velocity: 0.1 m/s }

lab:
  bent_pipe_length: 10 m
  # drift at the nominal ID (not the API 4.655 in): the 3-1/2 in chain of
  # 4 blocks that tests/unit/c47-lab-static.py computes stays the best pair
  casing: { od: 5 in, id: 4.78 in, drift: 4.78 in }
  chain_pipes: [2-3/8 DP 4.85, 2-7/8 DP 6.85, 3-1/2 DP 9.50, 4 DP 11.85, 4-1/2 DP 13.75]
  # Appendix D hangs the counterweight over one fixed pulley and uses g = 9.8.
  counterweight: { rigging: movable-pulley, sheave_efficiency: 0.95, max_mass: 500 kg,
                   gravity: 9.8 m/s^2 }
  low_side_max: 0.15 # 12.4 % of C-47 on the low side (designs/c47-buildup.yaml)

catalog: drillpipe

# The sized lab chain, frictionless and undamped, still for 1 s, then 20 s at a constant
# acceleration of 0.01 m/s^2 (2 m of travel: the chain model keeps each block's inclination).
simulation:
  chain: lab
  damping: 0
  friction: { law: resisting, mu: 0 }
  stepper: rk8pd
  block: { still_until: 1 s, accelerate_until: 21 s, acceleration: 0.01 m/s^2, end: 21 s }
  output_interval: 0.05 s
