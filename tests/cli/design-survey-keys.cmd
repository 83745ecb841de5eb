drag design/survey-keys.yaml
