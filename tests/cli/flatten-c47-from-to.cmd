flatten ../../designs/c47-buildup-survey.csv --from 750 --to "1400 m" --scale 65
