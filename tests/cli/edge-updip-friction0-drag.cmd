drag robust/updip-friction0.yaml --format csv
