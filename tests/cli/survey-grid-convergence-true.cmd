survey --grid-convergence 1.5 survey/vendor-true-northing.csv
