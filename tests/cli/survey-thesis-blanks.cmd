survey ../../designs/c47-buildup-survey-thesis.tsv
