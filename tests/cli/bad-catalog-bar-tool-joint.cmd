catalog bad/catalog-bar-tool-joint.yaml
