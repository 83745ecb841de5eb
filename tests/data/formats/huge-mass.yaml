# A pipe whose mass is absurd but a valid number: tables print it in exponent
# form, CSV in full (issue 17 item 8: it was a 63-digit integer cut at the
# cell width).
pipes:
  HUGE:
    kind: drillpipe
    od: 60.3 mm
    id: 50.7 mm
    mass: 1.3e304 kg/m
