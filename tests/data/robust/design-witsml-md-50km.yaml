name: WITSML md beyond 50 km
survey: ../witsml/md-50km.xml
section: { from: 0 m, to: 1000 m }
field:
  string: 2-3/8 DP 4.85
  friction: 0.25
lab:
  bent_pipe_length: 10 m
