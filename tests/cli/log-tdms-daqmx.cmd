log labview/public/raw1.tdms
