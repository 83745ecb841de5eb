survey --trajectory W1 dev/two-w1.dev
