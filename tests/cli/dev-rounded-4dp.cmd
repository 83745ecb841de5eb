survey dev/rounded-4dp.dev
