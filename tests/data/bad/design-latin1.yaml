survey: ../robust/survey.csv
section: { from: 300 m, to: 900 m }
field: { string: 2-3/8 DP 4.85 }
name: café
