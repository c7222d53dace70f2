# simserver-lite: targets are added by its issue.
