init ../../designs/volve-f11a-survey.csv
