survey dev/md-50km.dev
