survey --columns md=Tiefe,inc=Neigung,azi=Richtung survey/custom-names.csv
