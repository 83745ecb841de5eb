# C-47 with a negative wireline allowance: rejected at the key (exit 3).
name: C-47 with a negative wireline allowance
survey: { file: ../../../designs/c47-buildup-survey.csv }
section: { from: 740.5 m, to: 1408.5 m }
field:
  string: 2-3/8 DP 4.85
lab:
  wireline_allowance: -1 ft
