flatten ../../designs/c47-buildup-survey.csv --lab-length "1e-9 m"
