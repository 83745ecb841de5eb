name: fuzz seed
survey: { file: survey.csv, md_unit: m }
section: { from: 200 m, to: 800 m }
below:
  - { length: 100 m, inclination: 60 deg, azimuth: 45 deg }
  - { length: 50 m, inclination: 91.5 deg }
field:
  string:
    - { pipe: B, length: 100 m, stiff: yes }
    - { pipe: A }
  candidates: [A, B]
  friction: { cased: 0.2, open: 0.3, shoe: 500 m }
  mud_density: 1.2 sg
  youngs_modulus: 206 GPa
  gravity: 9.81 m/s^2
  contact_factor: 1.2732
  trip: { distance: 30 m, velocity: 0.1 m/s }
lab:
  bent_pipe_length: 10 m
  casing: { od: 5 in, id: 4.78 in }
  chain_pipes: [A]
  counterweight: { rigging: tackle, parts: 3, sheave_efficiency: 0.95, max_mass: 500 kg, gravity: 9.8 m/s^2 }
  springs: { min: 100 N/m, max: 10 kN/m }
  blocks: 20
  wireline: { rating: 5 kN }
catalog: catalog.yaml
