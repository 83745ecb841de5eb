survey survey/semicolon.csv --format csv
