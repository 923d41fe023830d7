"""lowthrust-tui: sizing power-limited (electric-propulsion) spacecraft, after NASA CR-121086."""

__version__ = "0.1.0"
