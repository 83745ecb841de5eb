name: md 1e12
survey: survey-md-1e12.csv
section: { from: 0 m, to: 1000 m }
field:
  string: 2-3/8 DP 4.85
  friction: 0.25
lab:
  bent_pipe_length: 10 m
