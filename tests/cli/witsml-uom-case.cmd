survey witsml/uom-case.xml
