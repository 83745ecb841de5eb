size keys/bad-spring-length.yaml
