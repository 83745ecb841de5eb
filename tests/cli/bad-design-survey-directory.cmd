drag bad/design-survey-directory.yaml
