flatten ../../designs/c47-buildup-survey-thesis.tsv --method chord
