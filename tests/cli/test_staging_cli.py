"""``lowthrust staging`` against a brute-force search of the same product (Eq. 27)."""

import argparse
import json
from pathlib import Path

import numpy as np
import pytest
from scipy.interpolate import RegularGridInterpolator

from lowthrust_tui.commands import staging
from lowthrust_tui.engine import high_thrust_stage_fraction

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "staging-example.toml"


def _run(path, capsys, as_json=True):
    parser = argparse.ArgumentParser()
    staging.add_parser(parser.add_subparsers())
    args = parser.parse_args(["staging", str(path)] + (["--json"] if as_json else []))
    code = args.handler(args)
    return code, capsys.readouterr()


def test_example_optimum_beats_a_fine_grid(capsys):
    code, out = _run(EXAMPLE, capsys)
    assert code == 0
    result = json.loads(out.out)
    problem = staging.load_staging(str(EXAMPLE))
    interp = RegularGridInterpolator((problem["V_D"], problem["V_C"]), problem["mu_H"],
                                     method="cubic")
    vd, vc = np.meshgrid(np.linspace(0, 5, 201), np.linspace(0, 4, 161), indexing="ij")
    mu_d = high_thrust_stage_fraction(vd, **problem["departure"])
    mu_c = high_thrust_stage_fraction(vc, **problem["capture"])
    product = mu_d * interp(np.stack([vd, vc], axis=-1)) * mu_c
    assert result["mu_L"] >= product.max() - 1e-6
    assert result["mu_L"] == pytest.approx(result["mu_D"] * result["mu_H"] * result["mu_C"])


def test_text_output(capsys):
    code, out = _run(EXAMPLE, capsys, as_json=False)
    assert code == 0 and "μ_L" in out.out and "km/s" in out.out


def test_bad_files_exit_2_with_one_line(tmp_path, capsys):
    cases = {
        "missing.toml": None,
        "syntax.toml": "[electric\n",
        "nosection.toml": "[departure]\nisp_s = 450\n",
        "badkey.toml": EXAMPLE.read_text().replace("isp_s = 450.0", "isp = 450.0"),
        "badtable.toml": EXAMPLE.read_text().replace("[0.5164, 0.5513, 0.5871, 0.6239, 0.6617]",
                                                     "[0.5164, 0.5513]"),
    }
    for name, text in cases.items():
        path = tmp_path / name
        if text is not None:
            path.write_text(text)
        code, out = _run(path, capsys)
        assert code == 2, name
        assert out.err.count("\n") == 1 and "Traceback" not in out.err, name
