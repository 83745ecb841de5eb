check orderable/bad-wireline-allowance.yaml
