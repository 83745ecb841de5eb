flatten ../../designs/c47-buildup-survey.csv --from "2500 ft" --to "4500 ft" --units field
