survey survey/blank-md.csv
