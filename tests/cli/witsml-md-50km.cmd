survey witsml/md-50km.xml
