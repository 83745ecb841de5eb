flatten ../../designs/c47-buildup-survey.csv --lab-length "10 kg"
