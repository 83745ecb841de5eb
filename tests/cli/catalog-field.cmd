catalog --units field --format csv ../../templates/catalogs/drillpipe.yaml
