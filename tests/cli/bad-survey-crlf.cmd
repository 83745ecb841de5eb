survey bad/survey-crlf.csv
