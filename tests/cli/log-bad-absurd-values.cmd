log labview/bad/absurd-values.tdms
