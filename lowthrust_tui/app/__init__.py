"""The Textual app: ``LowThrustApp(mission_path=None)``."""

from lowthrust_tui.app.app import LowThrustApp

__all__ = ["LowThrustApp"]
