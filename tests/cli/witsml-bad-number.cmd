survey witsml/bad-number.xml
