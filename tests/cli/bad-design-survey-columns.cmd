drag design/bad-survey-columns.yaml
