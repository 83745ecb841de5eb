survey dev/extra-columns.dev
