# The up-dip / azimuth-wrap survey with friction 0: the pull-out hookload at
# MD 100 m is the weight of the TVD span of the 3D well, w dTVD =
# 70.80461 N/m * 131.5369 m = 9313.42 N (minimum-curvature TVD; the unrolled 2D
# profile's is 131.50 m, since the section turns 20 deg).  Until issue 17 the
# soft-string interpolated inclination and azimuth linearly and printed 9311.
survey: updip-wrap.csv
section: { from: 100 m, to: 800 m }
field: { string: 2-3/8 DP 4.85, friction: 0 }
