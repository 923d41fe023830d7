"""The ``lowthrust`` command (filled in by the mission-analysis work)."""

from __future__ import annotations

import sys


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``lowthrust`` console script."""
    argv = sys.argv[1:] if argv is None else argv
    print("lowthrust: under construction")
    return 0
