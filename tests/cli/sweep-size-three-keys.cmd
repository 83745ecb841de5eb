sweep ../../designs/c47-buildup.yaml --vary field.friction=0:1999:1 --vary lab.bent_pipe_length=1:1000:1 --vary field.friction_open=1,2,3
