survey --trajectory 'Brønn 7' witsml/latin1.xml
