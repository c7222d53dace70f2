# Tests of scenarios are added by its issue.
