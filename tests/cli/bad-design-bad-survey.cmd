drag bad/design-bad-survey.yaml
