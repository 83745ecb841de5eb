survey ../../designs/c47-buildup-survey.csv --blocks
