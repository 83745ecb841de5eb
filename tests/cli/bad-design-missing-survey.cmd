drag bad/design-missing-survey.yaml
