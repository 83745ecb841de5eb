check orderable/bad-spring-length.yaml
