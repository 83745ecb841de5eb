survey --trajectory c47-ft witsml/c47-buildup.xml
