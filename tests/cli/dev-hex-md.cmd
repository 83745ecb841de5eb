survey dev/hex-md.dev
