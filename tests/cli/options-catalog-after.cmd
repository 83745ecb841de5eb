catalog drillpipe --format csv
