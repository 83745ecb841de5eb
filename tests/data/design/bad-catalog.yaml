# a catalog entry with its inside diameter larger than the outside
pipes:
  2-3/8 DP 4.85: { kind: drillpipe, od: 2.375 in, id: 1.995 in, nominal_weight: 4.85 ppf }
  broken: { kind: drillpipe, od: 2 in, id: 2.5 in }
