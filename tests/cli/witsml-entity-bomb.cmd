survey witsml/entity-bomb.xml
