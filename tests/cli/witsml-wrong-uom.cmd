survey witsml/wrong-uom.xml
