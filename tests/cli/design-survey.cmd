drag design/bad-survey.yaml
