size robust/design.yaml --set 'section.to=305 m'
