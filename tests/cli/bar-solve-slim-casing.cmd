size bar/volve-slim-casing.yaml --solve
