# The run of designs/fit-example.yaml (its log fit-example-log.csv) as LabVIEW
# records it on the rig (tdms): load cells in volts, encoder in mm, 50 Hz hum and
# the drive's spikes (made by make-run.py).  The fit must match the clean CSV's.
name: LabVIEW run (tdms) of the fit example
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
  logs:
  - file: ../run.tdms
    group: Rigg
    bpos: { channel: Encoder, unit: mm }
    top: { channel: Load Cell Top, scale: 2000 N/V, offset: 12 N }
    bottom:
      channel: Load Cell Bottom
      calibration: [[0 N, 0.0036667 V], [1000 N, 0.6696667 V], [2000 N, 1.3366667 V], [3000 N, 2.0036667 V], [4000 N, 2.6696667 V], [5000 N, 3.3366667 V]]
  loads: top
  filter: { despike: 5, lowpass: 10 Hz }
  fit:
    friction: { initial: 0.2, min: 0, max: 0.8 }
    damping: { initial: 300 N*s/m, min: 0 N*s/m }
  steady: { from: 4 s, to: 8 s }
