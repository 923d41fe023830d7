"""The engine must stay pure: importing it never pulls in Textual or Rich."""

import subprocess
import sys


def test_engine_does_not_import_textual():
    code = (
        "import sys, lowthrust_tui.engine as e; "
        "bad = [m for m in ('textual', 'rich') if m in sys.modules]; "
        "print(','.join(bad))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "", f"engine imported {out.stdout.strip()}"


def test_engine_import_does_not_load_scipy_optimize():
    """Cold start: scipy is imported lazily, where it is used."""
    code = "import sys, lowthrust_tui.engine; print('scipy.optimize' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
