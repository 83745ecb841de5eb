survey survey/bom-crlf.csv --format json
