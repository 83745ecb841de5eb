check orderable/bad-bent-pipe-length.yaml
