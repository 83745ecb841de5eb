log labview/public/big_endian.tdms --format json
