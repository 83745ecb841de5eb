survey witsml/tie-no-azi.xml
