simulate sim/field-no-design.yaml
