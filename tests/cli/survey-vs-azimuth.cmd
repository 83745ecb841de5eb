survey survey/vertical.csv --vs-azimuth 90 --format csv
