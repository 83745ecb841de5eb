log labview/bad/absurd-count.tdms
