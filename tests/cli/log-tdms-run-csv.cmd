log labview/run.tdms --format csv
