"""Benchmarks, test oracles and development tools of arc-tvc (not installed with the packages).

The scripts (scripts/bench*) and the tests import them; the runtime packages never do.
"""
