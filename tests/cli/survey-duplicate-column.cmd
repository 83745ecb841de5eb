survey survey/duplicate-column.csv
