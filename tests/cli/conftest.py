"""A stand-in analysis (the contract's report layout) and app for the CLI tests."""

from __future__ import annotations

import sys
import types

import pytest

import lowthrust_tui
from lowthrust_tui.errors import MissionError

NAN = float("nan")


def fake_report(mission: dict) -> dict:
    """A report dict in the contract's layout (numbers of Section VI-A; B infeasible)."""
    return {
        "mission": {"mission.name": mission["mission"]["name"],
                    "mission.kind": mission["mission"]["kind"],
                    "mission.duration_days": mission["mission"]["duration_days"]},
        "trajectory": {"T_D_days": 115.27, "T_H_days": 884.73, "T_C_days": 0.0,
                       "T_HP_days": 453.20, "T_p_days": 568.47, "J_D": 4.0865,
                       "J_H": 13.558, "J_C": 0.0, "J": 17.645,
                       "profile": "spiral departure + flyby"},
        "A": {"mean": "GM", "feasible": True, "reason": "", "C_km_s": 56.268, "isp_s": 5738.0,
              "eta": 0.88783, "mu_w": 0.29328, "mu_1": 0.59607, "mu_L": 0.30279,
              "alpha_w_max": 48.054, "m_0_kg": 19605.8, "m_L_kg": 5936.5},
        "B": {"mean": "GM", "feasible": False, "reason": "no real root: beyond the limit",
              "C_km_s": NAN, "eta": NAN, "m_0_kg": NAN, "m_L_kg": NAN, "mu_w": NAN,
              "mu_L": NAN},
        "warnings": ["alpha_w = 20 kg/kW differs from mass/power = 19.17 kg/kW"],
    }


class FakeReport:
    def __init__(self, mission):
        self.mission = mission

    def to_dict(self):
        return fake_report(self.mission)


def _fake_solve(mission, split_cache=None, progress=None):
    if mission["mission"]["name"] == "unanalysable":
        raise MissionError("mission.duration_days", "too short for any profile")
    return FakeReport(mission)


@pytest.fixture
def fake_analysis(monkeypatch):
    """Replace ``lowthrust_tui.analysis`` by the stand-in."""
    module = types.ModuleType("lowthrust_tui.analysis")
    module.solve = _fake_solve
    module.MissionError = MissionError
    monkeypatch.setitem(sys.modules, "lowthrust_tui.analysis", module)
    monkeypatch.setattr(lowthrust_tui, "analysis", module, raising=False)
    return module


@pytest.fixture
def fake_app(monkeypatch):
    """Replace ``lowthrust_tui.app`` by a recorder of what would have been opened."""
    opened = []

    class LowThrustApp:
        return_code = 0

        def __init__(self, mission_path=None):
            self.mission_path = mission_path

        def run(self):
            opened.append(self.mission_path)

    module = types.ModuleType("lowthrust_tui.app")
    module.LowThrustApp = LowThrustApp
    monkeypatch.setitem(sys.modules, "lowthrust_tui.app", module)
    monkeypatch.setattr(lowthrust_tui, "app", module, raising=False)
    return opened
