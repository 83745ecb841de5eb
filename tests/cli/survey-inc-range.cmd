survey survey/inc-range.csv
