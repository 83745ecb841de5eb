pipes: []
