survey witsml/no-azi.xml
