# the survey file does not exist
survey: { file: no-such-survey.csv }
section: { from: 740.5 m, to: 1408.5 m }
field:
  string: 2-3/8 DP 4.85
