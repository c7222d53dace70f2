# Tests of parser are added by its issue.
