name: robustness base
survey: ../robust/survey.csv
section: { from: 300 m, to: 900 m }
field: 5
lab:
  bent_pipe_length: 10 m
