init ../../designs/volve-f11a-survey.csv --dls-min 2 --hold-max '30 m' --lab-length 5 --format csv
