# A bendrig design: one lab bent-pipe experiment from a field well.
# Every key is documented in bendrig-design(5).  Quantities take units
# ("740.5 m", "4.85 ppf", "1.2 sg"); a bare number is SI, angles in degrees.
# Keys marked (optional) may be deleted: their defaults are shown.

name: My well, build-up section                  # (optional) free text

# The field survey (CSV/TSV with md, inc, azi columns), relative to this file.
survey: { file: my-survey.csv }                  # md_unit: ft if the header has none

# The bend to reproduce in the lab: both ends inside the survey.
section: { from: 740.5 m, to: 1408.5 m }

# (optional) The well below the section, top down; without it the survey
# below the section is used (or the bit sits at the section bottom).
below:
  - { length: 1829.5 m, inclination: 63.3 deg }
  - { length: 1099.6 m, inclination: 91.5 deg }

field:
  # A catalog id, or a list bottom first:
  #   string:
  #     - { pipe: 6-1/2 DC, length: 120 m }          # collars are stiff (eq. 22)
  #     - { pipe: 5 HWDP 49.30, length: 250 m }
  #     - { pipe: 5 DP 19.50 }                        # the top part reaches the surface
  string: 2-3/8 DP 4.85
  candidates: [2-3/8 DP 4.85, 2-7/8 DP 6.85]     # (optional) default: the string's top pipe
  friction: 0.25                                 # (optional) or { cased: 0.2, open: 0.3, shoe: 1200 m }
  buoyancy_factor: 1.0                           # (optional) or mud_density: 1.2 sg
  youngs_modulus: 206.8 GPa                      # (optional)
  gravity: 9.81 m/s^2                            # (optional)
  trip: { distance: 30 m, velocity: 0.1 m/s }    # (optional)
  contact_factor: 1                              # (optional) Cs, 1 .. 4/pi (eqs. 10-12)

lab:                                             # (optional)
  bent_pipe_length: 10 m
  casing: { od: 5 in, id: 4.78 in }
  chain_pipes: [2-3/8 DP 4.85, 2-7/8 DP 6.85]    # default: the candidates
  counterweight: { rigging: fixed-pulley, sheave_efficiency: 1, max_mass: 500 kg, gravity: 9.81 m/s^2 }
  # springs: { length: 0.48 m, min: 1000 N/m, max: 20000 N/m }  # free length; available range
  # min_clearance: 3 mm                          # least casing ID - block OD (fit check)
  # wireline_allowance: 3 m                      # per end outside the bent pipe
  # blocks: 3                                    # rigid blocks (default: automatic)
  # wireline: { rating: 10 kN }
  # circulation: false                           # true: draw the circulation-test parts

catalog: drillpipe                               # (optional) a shipped name or a path

# (optional) A Monte Carlo of uncertain inputs in the report (bendrig-design(5)):
# each sample sized, checked and verified with the design's pair held; the main
# job also writes mc.csv.  About 60 ms of CPU a sample for C-47.
# report:
#   monte_carlo:
#     samples: 200
#     seed: 1
#     sample:
#       field.friction: normal(0.25, 0.03)
