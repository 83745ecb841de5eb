survey survey/vertical.csv --vs-azimuth 90furlongs
