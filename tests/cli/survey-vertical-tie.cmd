survey survey/vertical.csv
