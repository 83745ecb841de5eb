flatten survey/turn.csv --format csv
