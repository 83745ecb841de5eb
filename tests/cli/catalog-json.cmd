catalog --format json ../../templates/catalogs/drillpipe.yaml
