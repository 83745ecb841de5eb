survy x.csv
