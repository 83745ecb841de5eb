# a section below the bend with a negative length
survey: { file: ../../../designs/c47-buildup-survey.csv }
section: { from: 740.5 m, to: 1408.5 m }
below:
  - { length: 1829.5 m, inclination: 63.3 deg }
  - { length: -1099.6 m, inclination: 91.5 deg }
field:
  string: 2-3/8 DP 4.85
