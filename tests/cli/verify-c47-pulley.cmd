verify ../../designs/c47-buildup.yaml --scaling froude --set lab.counterweight.rigging=movable-pulley
