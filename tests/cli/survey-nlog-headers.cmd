survey survey/nlog-depth-devi-azim.csv
