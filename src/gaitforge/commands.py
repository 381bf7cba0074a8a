"""Registers the subcommands that live beside their rooms (train, report, play, bench)."""

from __future__ import annotations


def add_commands(sub) -> None:
    """Add every room's subcommands to the ``gaitforge`` parser."""
