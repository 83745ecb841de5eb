fit labview/bad/mapping-csv.yaml
