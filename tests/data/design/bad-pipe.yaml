# a candidate that is not in the catalog (4.58 for 4.85)
survey: { file: ../../../designs/c47-buildup-survey.csv }
section: { from: 740.5 m, to: 1408.5 m }
field:
  string: 2-3/8 DP 4.85
  candidates: [2-3/8 DP 4.85, 2-3/8 DP 4.58]
