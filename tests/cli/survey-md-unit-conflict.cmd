survey survey/feet.csv --md-unit m
