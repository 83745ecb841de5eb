survey --trajectory nope witsml/c47-buildup.xml
