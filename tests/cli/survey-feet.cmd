survey survey/feet.csv --units field
