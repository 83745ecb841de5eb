survey dev/header-tvd-twice.dev
