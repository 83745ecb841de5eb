survey dev/negative-md.dev
