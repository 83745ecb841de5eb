survey ../../designs/c47-buildup-survey.csv --units field --format csv
