# A mixed string bottom first (collars, heavy-weight, drillpipe; as thesis
# Table 2), with friction by depth, through the upper part of the C-47 bend;
# the rest of the survey is the well below.
name: mixed string test
survey: { file: ../../../designs/c47-buildup-survey.csv }
section: { from: 740.5 m, to: 1200 m }
field:
  string:
    - { pipe: 6-1/2 DC, length: 60 m }
    - { pipe: 5 HWDP 49.30, length: 90 m }
    - { pipe: 5 DP 19.50 }
  friction: { cased: 0.2, open: 0.3, shoe: 1300 m }
  mud_density: 1.3 sg
