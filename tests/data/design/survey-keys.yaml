# survey.columns and survey.grid_convergence (issue 15)
survey:
  file: ../survey/custom-names.csv
  columns: md=Bohrlochteufe,inc=Neigung,azi=Richtung
  grid_convergence: 1.5 deg
section: { from: 0 m, to: 200 m }
field:
  string: 2-3/8 DP 4.85
