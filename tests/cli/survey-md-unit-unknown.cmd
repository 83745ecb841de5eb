survey survey/vertical.csv --md-unit furlong
