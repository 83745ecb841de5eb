size ../../designs/volve-f12-buildup.yaml --solve --set 'lab.casing.id=2.441 in' --set 'lab.casing.od=2.875 in'
