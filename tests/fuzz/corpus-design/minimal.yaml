survey: survey.csv
section: { from: 300 m, to: 900 m }
field: { string: A }
catalog: catalog.yaml
