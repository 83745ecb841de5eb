sweep ../../designs/c47-buildup.yaml --vary 'lab.bent_pipe_length=30,40 ft'
