survey witsml/c47-buildup.xml
