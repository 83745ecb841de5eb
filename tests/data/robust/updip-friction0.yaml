# The up-dip / azimuth-wrap survey with friction 0: the pull-out hookload at
# MD 100 m is the weight of the TVD span, w dTVD = 70.80461 N/m * 131.50 m =
# 9311 N, with dTVD of the unrolled 2D profile (`bendrig flatten`: 231.50 -
# 100 m; the 3D well's is 131.54 m, the section turns 20 deg).
survey: updip-wrap.csv
section: { from: 100 m, to: 800 m }
field: { string: 2-3/8 DP 4.85, friction: 0 }
