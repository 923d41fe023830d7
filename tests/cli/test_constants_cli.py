"""``lowthrust constants``: the regenerated constants beside the printed ones."""

import json
import subprocess
import sys

import pytest

from lowthrust_tui.engine import PRINTED_SPIRAL_CONSTANTS, edelbaum_spiral_constants


def _lowthrust(*args):
    return subprocess.run([sys.executable, "-m", "lowthrust_tui", *args],
                          capture_output=True, text=True, timeout=600)


def test_json_report_matches_the_engine():
    run = _lowthrust("constants", "--json")
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout)
    rows = {r["name"]: r for r in out["spiral_constants"]}
    assert rows["switch_Y"]["printed"] == PRINTED_SPIRAL_CONSTANTS["switch_Y"]
    assert rows["switch_Y"]["regenerated"] == pytest.approx(edelbaum_spiral_constants().switch_Y)
    assert out["gamma_fit"]["max_printed_error"] < 0.01
    assert "table_2_1" not in out


def test_text_report_and_bad_input():
    run = _lowthrust("constants")
    assert run.returncode == 0 and "switch_Y" in run.stdout and "1.746" in run.stdout
    bad = _lowthrust("constants", "--vc-over-c", "fast")
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "--vc-over-c" in bad.stderr
