catalog --format csv
