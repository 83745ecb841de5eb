catalog ../../templates/catalogs/drillpipe.yaml
