init init/vertical.csv --dls-min abc
