"""Errors that the command line reports as one line and exit code 2."""

import argparse


class UserError(Exception):
    """A problem with the user's input (flag, file, config, genome, run directory)."""


#: The largest seed: training seeds numpy's legacy generator (through SB3), which takes 32 bits.
SEED_MAX = 2**32 - 1


def seed_arg(s: str) -> int:
    """argparse ``type`` of every ``--seed``: a whole number in [0, SEED_MAX], else a one-line error."""
    try:
        v = int(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a whole number, got {s!r}") from None
    if not 0 <= v <= SEED_MAX:
        raise argparse.ArgumentTypeError(f"must be in [0, {SEED_MAX}], got {s}")
    return v


class OneLineParser(argparse.ArgumentParser):
    """argparse's parser with its errors (bad flag, bad value, missing argument) on one line, as every
    other input error of the CLI: ``gaitforge: error: <what> (see <command> --help)``, exit 2, where
    argparse's own would print its usage block first. Subcommand parsers are of this class too."""

    def error(self, message: str):
        self.exit(2, f"gaitforge: error: {message} (see {self.prog} --help)\n")
