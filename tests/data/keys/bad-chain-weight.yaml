# C-47 (designs/c47-buildup.yaml) with a lab.chain_weight that is neither dry
# nor buoyed: the loader rejects it at the key (exit 3).
name: C-47 with an unknown chain weight sizing
survey: { file: ../../../designs/c47-buildup-survey.csv }
section: { from: 740.5 m, to: 1408.5 m }
field:
  string: 2-3/8 DP 4.85
  trip: { distance: 30 m, velocity: 0.1 m/s }
lab:
  bent_pipe_length: 10 m
  casing: { od: 5 in, id: 4.78 in }
  chain_weight: wet
