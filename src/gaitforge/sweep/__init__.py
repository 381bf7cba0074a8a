"""Sweeps: many runs (seeds x settings of a sweep file) on Ray, each an ordinary run directory.

spec (the sweep file and its expansion into runs), store (the sweep directory), runner (Ray tasks
and the driver), summary (``sweep-report``), cli (the ``sweep`` and ``sweep-report`` commands).
"""
