# Tests of server are added by its issue.
