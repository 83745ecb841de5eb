survey survey/custom-names.csv
