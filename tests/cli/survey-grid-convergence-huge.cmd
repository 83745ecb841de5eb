survey --grid-convergence 1e300 survey/turn.csv
