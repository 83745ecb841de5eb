# C-47 (designs/c47-buildup.yaml) with the spring length written 19 for 19 in (issue 13 item 3):
# a bare number is metres, so the loader rejects it with the value and a hint.
name: C-47 with a unit slip in lab
survey: { file: ../../../designs/c47-buildup-survey.csv }
section: { from: 740.5 m, to: 1408.5 m }
field:
  string: 2-3/8 DP 4.85
  trip: { distance: 30 m, velocity: 0.1 m/s }
lab:
  casing: { od: 5 in, id: 4.78 in }
  springs: { length: 19 }
