"""Errors that the command line reports as one line and exit code 2."""


class UserError(Exception):
    """A problem with the user's input (flag, file, config, genome, run directory)."""
