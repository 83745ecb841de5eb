survey --columns md=Bohrlochteufe,inc=Neigung,azi=Richtung survey/custom-names.csv
