"""The engine package's names: every submodule's ``__all__``, imported on first use."""

import importlib
import subprocess
import sys

import lowthrust_tui.engine as engine


def test_every_public_name_of_every_submodule_is_an_engine_name_and_none_twice():
    seen: dict[str, str] = {}
    for submodule in engine.SUBMODULES:
        module = importlib.import_module(f"lowthrust_tui.engine.{submodule}")
        for name in module.__all__:
            assert name not in seen, f"{name} in both {seen[name]} and {submodule}"
            seen[name] = submodule
            assert getattr(engine, name) is getattr(module, name)
    assert set(seen) <= set(dir(engine))


def test_the_package_lists_every_submodule():
    from pathlib import Path

    files = {p.stem for p in Path(engine.__file__).parent.glob("*.py")
             if not p.stem.startswith("_")}
    # transfers* are the computed-transfer solvers, imported by name (casadi, scipy)
    assert files - {"transfers", "transfers_coast"} == set(engine.SUBMODULES)


def test_importing_the_engine_imports_no_submodule_and_a_name_only_its_own():
    code = ("import sys, lowthrust_tui.engine as e; before = sorted(m for m in sys.modules "
            "if m.startswith('lowthrust_tui.engine.')); e.heliocentric_requirement; "
            "after = sorted(m for m in sys.modules if m.startswith('lowthrust_tui.engine.')); "
            "print(before, 'lowthrust_tui.engine.approach' in after, "
            "'lowthrust_tui.engine.heliocentric' in after)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.split()
    assert out == ["[]", "False", "True"]


def test_an_unknown_name_is_an_attribute_error():
    import pytest

    with pytest.raises(AttributeError, match="no attribute 'no_such_thing'"):
        engine.no_such_thing  # noqa: B018
