survey --grid-convergence 1.5 survey/wellpath-grid.csv
