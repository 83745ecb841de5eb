drag robust/vertical.yaml --format csv
