survey dev/c47-buildup.dev
