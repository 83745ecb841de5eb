check orderable/parts-spring-rate.yaml
