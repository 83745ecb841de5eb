# A vertical well with friction 0.3: no normal force, so the pull-out
# hookload is the string weight w L = 4.85 ppf (70.80461 N/m) * 1000 m = 70805 N.
survey: vertical.csv
section: { from: 0 m, to: 1000 m }
field: { string: 2-3/8 DP 4.85, friction: 0.3 }
