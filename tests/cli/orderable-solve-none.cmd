size ../../designs/volve-f12-buildup.yaml --solve --set 'lab.casing.id=4.276 in' --set 'lab.casing.od=5 in'
