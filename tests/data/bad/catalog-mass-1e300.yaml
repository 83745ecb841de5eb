pipes:
  2-3/8 DP 4.85: { kind: drillpipe, od: 2.375 in, id: 1.995 in, nominal_weight: 4.85 ppf }
  2-7/8 DP 6.85: { kind: drillpipe, od: 2.875 in, id: 2.441 in, nominal_weight: 6.85 ppf }
  6-1/4 DC: { kind: collar, od: 6.25 in, id: 2.8125 in, mass: 1e300 kg/m }
