"""The runner's one exception."""


class RunnerError(Exception):
    """A run that cannot go on, with the reason for the user."""
