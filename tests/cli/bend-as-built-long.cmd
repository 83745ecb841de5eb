bend bend/long.yaml --format csv
