drag design/bad-pipe.yaml
