size ../../designs/volve-f12-buildup.yaml --set 'field.string=100 mm BAR'
