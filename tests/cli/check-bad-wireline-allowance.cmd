check keys/bad-wireline-allowance.yaml --units field
