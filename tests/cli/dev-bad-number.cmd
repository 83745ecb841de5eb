survey dev/bad-number.dev
