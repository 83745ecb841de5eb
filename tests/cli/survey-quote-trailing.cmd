survey robust/survey-quote-trailing.csv
