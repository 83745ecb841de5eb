fit labview/bad/missing-channel.yaml
