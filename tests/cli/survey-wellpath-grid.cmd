survey survey/wellpath-grid.csv
