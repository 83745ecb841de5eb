drag bad/design-comment-only.yaml
