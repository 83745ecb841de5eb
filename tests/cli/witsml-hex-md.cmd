survey witsml/hex-md.xml
