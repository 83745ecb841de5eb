fit labview/run-lvm.yaml
