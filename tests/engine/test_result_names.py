"""Engine results name their units one way (C_km_s, isp_s) and type their fields."""

from __future__ import annotations

import dataclasses
import inspect

import pytest

from lowthrust_tui import engine
from lowthrust_tui.engine._common import EngineResult

G0 = 9.80665  # standard gravity [m/s^2], exact by definition


def _result_classes():
    import lowthrust_tui.engine as package

    seen = {}
    for module in list(vars(package).values()):
        if inspect.ismodule(module) and module.__name__.startswith("lowthrust_tui.engine"):
            for obj in vars(module).values():
                if inspect.isclass(obj) and issubclass(obj, EngineResult) \
                        and dataclasses.is_dataclass(obj):
                    seen[obj.__qualname__] = obj
    return sorted(seen.values(), key=lambda c: c.__qualname__)


def test_no_result_field_is_typed_any_or_object():
    classes = _result_classes()
    assert len(classes) > 20
    for cls in classes:
        for f in dataclasses.fields(cls):
            assert str(f.type) not in ("Any", "object"), f"{cls.__name__}.{f.name}"


def test_an_exhaust_velocity_is_always_C_km_s_beside_isp_s():
    for cls in _result_classes():
        names = {f.name for f in dataclasses.fields(cls)}
        assert "C" not in names or cls.__name__ in ("HyperbolicOffsets",), cls.__name__
        if "C_km_s" in names and cls.__module__.endswith((".sizing", ".mission")):
            assert "isp_s" in names, cls.__name__


@pytest.mark.parametrize("variation", ["A", "B", "C", "D"])
def test_every_variation_computes_isp_from_its_C_in_the_engine(variation):
    alpha_w, J, T_p, d, m_w = 20.0, 17.645, 568.47, 20.0, 5750.0
    r = {"A": lambda: engine.constant_thrust_optimum(alpha_w, J, T_p, d),
         "B": lambda: engine.fixed_power_system(alpha_w, J, m_w, d, T_p=T_p),
         "C": lambda: engine.fixed_power_and_gross_mass(alpha_w, J, m_w, 27400.0, d, T_p=T_p),
         "D": lambda: engine.given_powerplant_and_net_mass(alpha_w, J, m_w, 5940.0, d,
                                                           T_p=T_p)}[variation]()
    assert r.feasible
    assert r.isp_s == pytest.approx(r.C_km_s * 1000.0 / G0, rel=1e-14)


def test_the_old_name_C_reads_the_same_number():
    r = engine.constant_thrust_optimum(20.0, 17.645, 568.47, 20.0)
    assert r.C == r.C_km_s == pytest.approx(56.268, abs=5e-4)
    assert "C" not in r.as_dict() and "C_km_s" in r.as_dict()
