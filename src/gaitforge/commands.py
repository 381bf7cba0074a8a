"""Registers the subcommands that live beside their rooms (train, collect, champion, bench, sweep, sweep-report,
report, play, gait, eval, map, results, walking-results, worlds-results, generalisation-results, map-results)."""

from __future__ import annotations


def add_commands(sub) -> None:
    """Add every room's subcommands to the ``gaitforge`` parser."""
    from .run.cli import add_train_commands

    add_train_commands(sub)
    from .run.collect import add_collect_command

    add_collect_command(sub)
    from .run.champion_cli import add_champion_command

    add_champion_command(sub)
    from .bench import add_bench_commands

    add_bench_commands(sub)
    from .sweep.cli import add_sweep_commands  # Ray is imported only when a sweep starts

    add_sweep_commands(sub)
    try:
        from .report.cli import add_report_commands
    except ImportError:  # the report room may be absent in a partial install
        return
    add_report_commands(sub)
    from .analysis.cli import add_analysis_commands

    add_analysis_commands(sub)
    from .report.map import add_map_command  # a MAP-Elites run's archive judged by the final policy, as a page

    add_map_command(sub)
    from .studies.seed_reproduction import add_results_commands

    add_results_commands(sub)
    from .studies.walking import add_walking_commands

    add_walking_commands(sub)
    from .studies.worlds import add_worlds_commands

    add_worlds_commands(sub)
    from .studies.generalisation import add_generalisation_commands

    add_generalisation_commands(sub)
    from .studies.map import add_map_results_command

    add_map_results_command(sub)
