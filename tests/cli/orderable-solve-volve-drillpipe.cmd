size ../../designs/volve-f12-buildup.yaml --solve --set 'lab.chain_pipes=[3-1/2 DP 15.50, 4 DP 15.70, 4-1/2 DP 20.00]'
