survey survey/one-station.csv
