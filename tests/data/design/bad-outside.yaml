# the section ends below the survey (TD 1408.5 m)
survey: { file: ../../../designs/c47-buildup-survey.csv }
section: { from: 740.5 m, to: 1500 m }
field:
  string: 2-3/8 DP 4.85
