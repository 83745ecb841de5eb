survey bad/survey-unterminated-quote.csv
