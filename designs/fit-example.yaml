# Worked example of `bendrig fit` (issue 8): the thesis's four-block chain
# (Tables 6-8) pulled out at 0.1 m/s, and a rig log synthesized from it with
# the KNOWN friction factor mu = 0.27 and damping 800 N*s/m plus 1 % Gaussian
# noise on the loads (seeded), so the fit can be checked against the truth:
#
#   bendrig fit designs/fit-example.yaml --synthesize designs/fit-example-log.csv \
#       --noise 0.01 --seed 8          # (re)make the log from the simulation below
#   bendrig fit designs/fit-example.yaml                 # fit it back from 0.2 and 300
#   bendrig fit designs/fit-example.yaml --format json
#   bendrig fit designs/fit-example.yaml --static        # eq. (8) only
#
# The pull is fast (0.1 m/s) and the log is sampled at 200 Hz because the
# damping shows in the load only through D*v: at the thesis's 3 mm/s it adds
# about 10 N to a 5400 N load, far below 1 % noise, and cannot be fitted.
name: fit worked example (thesis chain, mu 0.27, damping 800 N*s/m)
simulation:
  chain:                     # deepest block first (thesis Table 6)
    - { mass: 2000 kg,  inclination: 1.57 rad, inclination_change: 0 rad,    spring: 277310 N/m }
    - { mass: 20.38 kg, inclination: 1.32 rad, inclination_change: 0.25 rad, spring: 4151 N/m }
    - { mass: 20.38 kg, inclination: 0.84 rad, inclination_change: 0.22 rad, spring: 4151 N/m }
    - { mass: 20.38 kg, inclination: 0.31 rad, inclination_change: 0.31 rad, spring: 277310 N/m }
  damping: 800 N*s/m         # the truth the log was made with
  friction: { law: resisting, mu: 0.27 }
  buoyancy_factor: 0.79
  gravity: 9.81 m/s^2
  block: { still_until: 1 s, accelerate_until: 1.5 s, acceleration: 0.2 m/s^2, end: 8 s }
  block_motion: continuous
  output_interval: 0.005 s   # the log's sample interval (200 Hz)
measurements:
  logs: [fit-example-log.csv]
  loads: top                 # fit the top load cell only (the log also has the bottom one)
  fit:
    friction: { initial: 0.2, min: 0, max: 0.8 }
    damping: { initial: 300 N*s/m, min: 0 N*s/m }
  steady: { from: 4 s, to: 8 s }
