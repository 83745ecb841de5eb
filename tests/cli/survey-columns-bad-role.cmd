survey --columns md=A,dip=B survey/custom-names.csv
