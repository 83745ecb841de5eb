name: robustness base
survey: survey-decreasing-md.csv
section: { from: 300 m, to: 900 m }
field:
  string: 2-3/8 DP 4.85
  friction: 0.25
lab:
  bent_pipe_length: 10 m
