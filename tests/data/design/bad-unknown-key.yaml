# field.fricton is misspelt
survey: { file: ../../../designs/c47-buildup-survey.csv }
section: { from: 740.5 m, to: 1408.5 m }
field:
  string: 2-3/8 DP 4.85
  fricton: 0.25
