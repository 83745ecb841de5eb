size bar/volve-slim-casing.yaml --solve --format csv --units field
