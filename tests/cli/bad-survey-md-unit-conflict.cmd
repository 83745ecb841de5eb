survey --md-unit ft robust/survey.csv
