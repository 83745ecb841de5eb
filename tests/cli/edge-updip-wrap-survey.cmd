survey robust/updip-wrap.csv
