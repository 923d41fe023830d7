"""``python -m lowthrust_tui`` runs the ``lowthrust`` command."""

from lowthrust_tui.cli import main

if __name__ == "__main__":
    raise SystemExit(main())
