init init/vertical.csv
