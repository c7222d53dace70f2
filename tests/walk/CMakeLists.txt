# Tests of walk are added by its issue.
