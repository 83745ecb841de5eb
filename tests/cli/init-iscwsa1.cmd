init ../../designs/iscwsa1-survey.csv
