drag design/mixed-string.yaml --string --stations
