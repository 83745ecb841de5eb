log labview/bad/truncated.tdms
