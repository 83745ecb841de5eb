survey survey/vertical.csv --md-unit ft --format csv
