"""The ``lowthrust`` command: subcommands, formats, exit statuses (against a stand-in analysis)."""

from __future__ import annotations

import csv
import io
import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from lowthrust_tui import cli, missionfile, report, schema

ROOT = Path(__file__).resolve().parents[2]
SATURN = str(missionfile.preset_path("saturn-flyby-snap50"))


def run(capsys, *argv):
    status = cli.main(list(argv))
    out, err = capsys.readouterr()
    return status, out, err


# --- solve ------------------------------------------------------------------------------------


def test_solve_text(capsys, fake_analysis):
    status, out, err = run(capsys, "solve", SATURN)
    assert status == 0 and err == ""
    lines = out.splitlines()
    assert lines[0] == "Saturn flyby, SNAP-50-type power system"
    assert "Trajectory: spiral departure + flyby" in lines
    assert any(line.split()[:1] == ["T_H"] and "884.73" in line and line.endswith("days")
               for line in lines)
    assert any(line.strip().startswith("μ_L") and "0.30279" in line for line in lines)
    assert any("19,606" in line and line.endswith("kg") for line in lines)
    assert "B. Fixed power system (optimum C and gross mass) (GM)" in lines
    assert "  infeasible: no real root: beyond the limit" in lines
    assert "Warnings" in lines and any("19.17" in line for line in lines)


def test_solve_text_columns_are_aligned(capsys, fake_analysis):
    _, out, _ = run(capsys, "solve", SATURN)
    rows = [line for line in out.splitlines() if line.startswith("  ") and
            not line.startswith("  -") and "infeasible" not in line]
    assert len(rows) == 9 + 9  # trajectory (profile is in the heading) + feasible A
    ends = {re.search(r"([-\d,.—]+)(  [^\s\d]\S*)?$", line).end(1) for line in rows}
    assert len(ends) == 1  # numbers right-aligned in one column across all sections
    starts = {line.index(line.split()[1], 2 + len(line.split()[0])) for line in rows}
    assert len(starts) == 1  # labels start in one column


def test_solve_json(capsys, fake_analysis):
    status, out, _ = run(capsys, "solve", SATURN, "--json")
    assert status == 0
    data = json.loads(out)
    assert data["trajectory"]["J"] == 17.645
    assert data["A"]["mu_L"] == 0.30279
    assert data["B"]["feasible"] is False
    assert data["B"]["C_km_s"] is None  # NaN -> null
    assert "NaN" not in out
    assert data["warnings"]


def test_solve_markdown(capsys, fake_analysis):
    status, out, _ = run(capsys, "solve", SATURN, "--markdown")
    assert status == 0
    assert out.startswith("# Saturn flyby, SNAP-50-type power system\n")
    assert "## A. Maximum net mass fraction (GM)" in out
    assert "| net (payload) fraction | μ_L | 0.30279 |  |" in out
    assert "| total J | J | 17.6450 | m²/s³ |" in out
    assert "**Infeasible:** no real root: beyond the limit" in out
    assert "## Warnings" in out


def test_solve_csv(capsys, fake_analysis):
    status, out, _ = run(capsys, "solve", SATURN, "--csv")
    assert status == 0
    rows = list(csv.reader(io.StringIO(out)))
    assert rows[0] == ["section", "quantity", "value", "unit"]
    assert all(len(r) == 4 for r in rows)
    by_key = {(r[0], r[1]): r for r in rows[1:]}
    assert by_key[("trajectory", "J")][2:] == ["17.645", "m²/s³"]
    assert float(by_key[("A", "C_km_s")][2]) == 56.268 and by_key[("A", "C_km_s")][3] == "km/s"
    assert by_key[("B", "feasible")][2] == "false"
    assert by_key[("B", "mu_L")][2] == ""  # NaN -> empty
    assert ("warnings", "warning") in by_key


def test_formats_are_exclusive(capsys, fake_analysis):
    status, out, err = run(capsys, "solve", SATURN, "--json", "--csv")
    assert status == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("lowthrust: error: ")


def test_solve_preset_by_name(capsys, fake_analysis):
    status, out, _ = run(capsys, "solve", "saturn-flyby-snap50", "--json")
    assert status == 0 and json.loads(out)["A"]["mu_L"] == 0.30279


def test_bad_file_is_one_line_exit_2(capsys, fake_analysis, tmp_path):
    path = tmp_path / "saturn.toml"
    path.write_text("[mission]\nduration_days = 1000\n[powerplant]\n"
                    "specific_mass_kg_per_kw = -5\n")
    status, out, err = run(capsys, "solve", str(path))
    assert status == 2 and out == ""
    assert err == (f"lowthrust: error: {path}: powerplant.specific_mass_kg_per_kw = -5: "
                   "out of range: allowed 0.1 <= value <= 1000 kg/kW\n")


@pytest.mark.parametrize("text, words", [
    ("[mission\n", "invalid TOML"),
    ("[misson]\n", "did you mean 'mission'?"),
    ("[mission]\nduraton_days = 3\n", "did you mean 'duration_days'?"),
])
def test_file_errors_exit_2(capsys, fake_analysis, tmp_path, text, words):
    path = tmp_path / "m.toml"
    path.write_text(text)
    status, _, err = run(capsys, "solve", str(path))
    # one line per problem (a missing required field too), the first the one named
    lines = err.splitlines()
    assert status == 2 and words in lines[0]
    assert all(line.startswith("lowthrust: error: ") for line in lines)


def test_missing_file_suggests_a_preset(capsys, fake_analysis):
    status, _, err = run(capsys, "solve", "saturn")
    assert status == 2
    assert "no such file or preset (did you mean 'saturn-flyby-snap50'?)" in err


def test_mission_error_from_the_analysis_exits_2(capsys, fake_analysis, tmp_path):
    path = tmp_path / "m.toml"
    path.write_text('[mission]\nname = "unanalysable"\nduration_days = 5\n'
                    "[powerplant]\nspecific_mass_kg_per_kw = 5\n")
    status, _, err = run(capsys, "solve", str(path))
    assert status == 2
    assert err == (f"lowthrust: error: {path}: mission.duration_days: too short for any "
                   "profile\n")


@pytest.mark.parametrize("argv", [["solve"], ["solve", "a", "b"], ["--bogus"],
                                  ["fields", "--xml"], ["presets", "extra"]])
def test_argument_errors_are_one_line_exit_2(capsys, argv):
    status, out, err = run(capsys, *argv)
    assert status == 2 and out == ""
    assert err.startswith("lowthrust: error: ") and err.count("\n") == 1


def test_help_and_version(capsys):
    status, out, _ = run(capsys, "--help")
    assert status == 0 and "solve" in out and "presets" in out
    status, out, _ = run(capsys, "--version")
    assert status == 0 and out.startswith("lowthrust ")


# --- open (the app) ---------------------------------------------------------------------------


def test_no_arguments_opens_the_app_on_the_saturn_preset(capsys, fake_app):
    status, _, _ = run(capsys)
    assert status == 0
    assert fake_app == [SATURN]


def test_file_argument_opens_the_app_on_it(capsys, fake_app, tmp_path):
    path = tmp_path / "mine.toml"
    path.write_text(missionfile.dumps(missionfile.load(SATURN)))
    assert run(capsys, str(path))[0] == 0
    assert fake_app == [str(path)]


def test_a_new_toml_path_opens_the_app_to_create_it(capsys, fake_app, tmp_path):
    path = tmp_path / "new-mission.toml"
    assert run(capsys, str(path))[0] == 0
    assert fake_app == [str(path)] and not path.exists()
    status, _, err = run(capsys, str(tmp_path / "no-such-folder" / "x.toml"))
    assert status == 2 and "no such file" in err


def test_a_file_that_is_not_toml_does_not_open_the_app(capsys, fake_app, tmp_path):
    path = tmp_path / "bad.toml"
    for content, words in ((b"[nope\n", "invalid TOML"), (b"\xff\xfe", "not UTF-8")):
        path.write_bytes(content)
        status, _, err = run(capsys, str(path))
        assert status == 2 and fake_app == [] and words in err


def test_a_file_with_refused_values_opens_the_app_and_solve_lists_them_all(
        capsys, fake_app, tmp_path):
    """Issue 20 item 9: the app opens what it can; ``solve`` refuses, every problem said."""
    path = tmp_path / "bad.toml"
    path.write_text("[nope]\n[mission]\nduration_days = -3\n[powerplant]\n"
                    "specific_mass_kg_per_kw = 20\n")
    assert run(capsys, str(path))[0] == 0 and fake_app == [str(path)]
    status, _, err = run(capsys, "solve", str(path))
    lines = err.splitlines()
    assert status == 2 and len(lines) == 2
    assert "[nope]: unknown section" in lines[0]
    assert "mission.duration_days = -3: out of range" in lines[1]


# --- presets, fields ------------------------------------------------------------------------


def test_presets_lists_names_and_descriptions(capsys):
    status, out, _ = run(capsys, "presets")
    assert status == 0
    lines = out.splitlines()
    assert len(lines) == len(missionfile.presets())
    saturn = next(line for line in lines if line.startswith("saturn-flyby-snap50 "))
    assert "Section VI-A" in saturn


def test_fields_table_is_generated_from_the_schema(capsys):
    status, out, _ = run(capsys, "fields")
    assert status == 0
    lines = out.splitlines()
    assert lines[0].split() == ["key", "symbol", "unit", "range", "default", "help"]
    assert len(lines) == 1 + len(schema.FILE_FIELDS)
    for field, line in zip(schema.FILE_FIELDS, lines[1:]):
        assert line.startswith(field.path)
        assert field.range_text() in line


def test_committed_docs_match_the_generator(capsys):
    status, out, _ = run(capsys, "fields", "--markdown")
    assert status == 0
    committed = (ROOT / "docs" / "mission-file.md").read_text(encoding="utf-8")
    assert committed == out, "regenerate: python -m lowthrust_tui.cli fields --markdown " \
                             "> docs/mission-file.md"
    for field in schema.FIELDS:
        assert f"`{field.key}`" in out


# --- calculators ----------------------------------------------------------------------------


def test_calculator_subcommands_are_wired_when_present(capsys, monkeypatch):
    import types

    calls = []
    module = types.ModuleType("lowthrust_tui.commands.approach")

    def add_parser(subparsers):
        p = subparsers.add_parser("approach", help="fake")
        p.add_argument("--E1")
        return p

    module.add_parser = add_parser
    module.run = lambda args: calls.append(args.E1) or 0
    monkeypatch.setattr(cli, "_calculators", lambda: [module])
    assert run(capsys, "approach", "--E1", "0.5")[0] == 0
    assert calls == ["0.5"]


def test_missing_calculator_modules_are_skipped():
    for module in cli._calculators():
        assert hasattr(module, "add_parser") and hasattr(module, "run")


# --- report formatting ----------------------------------------------------------------------


def test_json_is_strict_and_nan_free():
    data = {"A": {"x": math.nan, "y": [math.inf, 1.0]}, "warnings": []}
    text = report.to_json(data)
    assert json.loads(text) == {"A": {"x": None, "y": [None, 1.0]}, "warnings": []}


def test_unknown_quantities_are_still_shown():
    text = report.to_text({"mission": {"name": "X"}, "A": {"new_thing": 1.5}})
    assert "new_thing" in text and "1.5" in text


# --- the installed-style entry ----------------------------------------------------------------


def test_python_dash_m_entry(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run([sys.executable, "-m", "lowthrust_tui", "presets"], cwd=tmp_path,
                          env=env, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0 and "saturn-flyby-snap50" in done.stdout
    done = subprocess.run([sys.executable, "-m", "lowthrust_tui", "solve", SATURN, "--json"],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert round(json.loads(done.stdout)["A"]["mu_L"], 5) == 0.30279
    bad = tmp_path / "bad.toml"
    bad.write_text("[mission]\nduration_days = 'soon'\n")
    done = subprocess.run([sys.executable, "-m", "lowthrust_tui", "solve", str(bad)],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.count("\n") == 2 and "Traceback" not in done.stderr  # 2 problems
    assert 'duration_days = "soon"' in done.stderr.splitlines()[0]


CRASHING_APP = """
import functools, sys
from textual.app import App
from lowthrust_tui import cli
from lowthrust_tui.app import LowThrustApp

def crash(self):
    raise RuntimeError("a bug in the app")

LowThrustApp.on_mount = crash
LowThrustApp.run = functools.partialmethod(App.run, headless=True, size=(100, 30))
sys.exit(cli.main(sys.argv[1:]))
"""


@pytest.mark.parametrize("argv", [[SATURN], ["open", "new-mission.toml"]])
def test_a_crash_in_the_app_exits_non_zero(tmp_path, argv):
    """Issue 21 item 2: the app's traceback used to end in status 0."""
    env = {**os.environ, "PYTHONPATH": str(ROOT), "XDG_CONFIG_HOME": str(tmp_path),
           "XDG_CACHE_HOME": str(tmp_path)}
    done = subprocess.run([sys.executable, "-c", CRASHING_APP, *argv], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 1, (done.returncode, done.stderr[-2000:])
    assert "a bug in the app" in done.stdout + done.stderr
