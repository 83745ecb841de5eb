fit labview/bad/lowpass-nyquist.yaml
