# scenarios: targets are added by its issue.
