survey witsml/md-order.xml
