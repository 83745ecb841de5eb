# A design from a public survey, written from bendrig(1), bendrig-design(5)
# and the README alone (the review of 2026-12-23): the first build of ISCWSA
# test well No. 2, the Gulf of Mexico "fish-hook" well (iscwsa2-survey.csv
# names its source), MD 2000 to 3600 ft, vertical to 32 deg at 2 deg/100 ft
# at azimuth 2 deg; the well below is the survey (hold, a 120 deg azimuth
# turn at 32 deg, build-and-turn to 60 deg, hold to 12500 ft).
# The string, mud, friction and lab rig are an illustrative choice, not part
# of the published data.  tests/cli/review-iscwsa2-check runs check on it.
#
# What it shows: the 8900 ft of string below pull 10626 N at the lab (lab
# lower force, factor 48.77), 1083 kg on a direct hang, so the counterweight
# hangs from a movable pulley (fixed-pulley orders 841 kg, above the 500 kg
# available).  Only the 4-3/4 in collar is heavy enough (39.7 kg/m needed)
# for its blocks and springs to fit the 10 m bent pipe after the 0.615 m
# trip, with 0.059 m to spare, but it passes the 4.767 in drift by only
# 0.4 mm, below the 3 mm min_clearance: fit FAILs (a bent casing ovalizes;
# the reviewer who wrote this would not order it), so no pair passes and
# `size --solve` says why.  A 5-1/2 in 14 ppf casing (drift 4.887 in) would
# give the collar 3.5 mm.
name: ISCWSA No. 2 first build MD 2000-3600 ft, 4 in string, 10 m bent pipe
survey: { file: iscwsa2-survey.csv }
section: { from: 2000 ft, to: 3600 ft }
field:
  string: 4 DP 14.00
  candidates: [3-1/2 DP 13.30, 4 DP 14.00, 5 DP 19.50]
  friction: 0.25
  mud_density: 10.5 ppg
  trip: { distance: 30 m, velocity: 0.1 m/s }
lab:
  bent_pipe_length: 10 m
  casing: { pipe: 5-1/2 CSG 17.00 }
  chain_pipes: [3-1/2 DP 15.50, 4 DP 15.70, 4-1/2 DP 20.00, 3-1/2 HWDP 25.30, 4-3/4 DC]
  counterweight: { rigging: movable-pulley, max_mass: 500 kg }
catalog: drillpipe
