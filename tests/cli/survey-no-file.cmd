survey survey/no-such-file.csv
