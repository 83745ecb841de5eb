check keys/bad-chain-weight.yaml
