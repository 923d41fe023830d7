"""Widgets of the app: the schema-generated mission form and the results panel."""

from .form import CellInput, CellSelect, MissionForm
from .results import ResultsPanel

__all__ = ["CellInput", "CellSelect", "MissionForm", "ResultsPanel"]
