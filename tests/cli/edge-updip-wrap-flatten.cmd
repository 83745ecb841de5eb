flatten robust/updip-wrap.csv --from 100 --to 800
