# C-47 with heavy-weight chain pipe in a catalog casing (issue 13 item 4):
# 5-1/2 CSG 17.00 gives od, id and its drift 4.767 in; 3-1/2 HWDP blocks are
# cut with their 4-3/4 in tool joints (0.017 in under the drift: WARN), the
# 4 HWDP's 5-1/4 in tool joint does not pass (FAIL).
name: C-47 with heavy-weight chain pipe
survey: { file: ../../../designs/c47-buildup-survey.csv }
section: { from: 740.5 m, to: 1408.5 m }
field:
  string: 2-3/8 DP 4.85
  candidates: [2-3/8 DP 4.85]
  trip: { distance: 30 m, velocity: 0.1 m/s }
lab:
  casing: { pipe: 5-1/2 CSG 17.00 }
  chain_pipes: [3-1/2 HWDP 25.30, 4 HWDP 29.70]
  low_side_max: 0.15
