survey survey/azi-range.csv
