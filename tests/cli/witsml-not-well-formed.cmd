survey witsml/not-well-formed.xml
