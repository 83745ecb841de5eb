survey witsml/deep.xml
