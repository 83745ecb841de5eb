survey dev/header-unknown.dev
