# agent: targets are added by its issue.
