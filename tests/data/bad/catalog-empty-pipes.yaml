pipes: {}
