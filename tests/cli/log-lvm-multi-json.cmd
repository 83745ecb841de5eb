log labview/public/multi_time_column.lvm --format json
