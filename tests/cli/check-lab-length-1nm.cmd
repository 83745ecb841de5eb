check robust/design.yaml --set 'lab.bent_pipe_length=1e-9 m'
