survey survey/md-order.csv
