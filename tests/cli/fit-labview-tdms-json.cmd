fit labview/run-tdms.yaml --format json
