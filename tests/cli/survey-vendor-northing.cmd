survey --format csv survey/vendor-true-northing.csv
