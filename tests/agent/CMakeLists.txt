# Tests of agent are added by its issue.
