name: mud density written without its unit
survey: survey.csv
section: { from: 0 m, to: 1000 m }
field:
  string: 2-3/8 DP 4.85
  friction: 0.25
  mud_density: 1.30
lab:
  bent_pipe_length: 10 m
