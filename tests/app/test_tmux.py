"""Drive the real app in a real terminal: tmux, send keys, read the pane."""

from __future__ import annotations

import os
import shlex
import shutil
import subprocess
import sys
import time
import uuid
from pathlib import Path

import pytest

from lowthrust_tui.app import bridge

from .harness import SATURN, expected_cells, saturn_mission

ROOT = Path(__file__).resolve().parents[2]

pytestmark = pytest.mark.skipif(shutil.which("tmux") is None,
                                reason="tmux is not installed: the real-terminal test needs it")


#: a private tmux server: nothing shared with other tmux users, default options
SOCKET = f"lowthrust-test-{os.getpid()}"


def _tmux(*args: str, check: bool = False) -> str:
    return subprocess.run(["tmux", "-L", SOCKET, *args], capture_output=True, text=True,
                          check=check).stdout


def _type(session: str, *keys: str) -> None:
    """Send keys one at a time, as a person types. (A single burst such as
    ``BSpace BSpace x`` loses keys in Textual 8.2.8's input parser, in a bare Input too.)"""
    for key in keys:
        _tmux("send-keys", "-t", session, key)
        time.sleep(0.05)


def _wait_for(session: str, text: str, timeout: float = 20.0) -> str:
    deadline = time.monotonic() + timeout
    pane = ""
    while time.monotonic() < deadline:
        pane = _tmux("capture-pane", "-p", "-t", session)
        if text in pane:
            return pane
        time.sleep(0.1)
    raise AssertionError(f"{text!r} never appeared; the pane was:\n{pane}")


def test_real_terminal_session(tmp_path):
    session = f"lowthrust-test-{uuid.uuid4().hex[:8]}"
    work = tmp_path / "mission.toml"
    work.write_text(SATURN.read_text())
    # The environment goes in the command: a running tmux server ignores the client's.
    # (COLUMNS/LINES from pytest's environment would override the pane's size)
    command = (f"env -u COLUMNS -u LINES PYTHONPATH={shlex.quote(str(ROOT))} "
               f"TERM=xterm-256color "
               f"{shlex.quote(sys.executable)} -m lowthrust_tui {shlex.quote(str(work))}")
    _tmux("-f", "/dev/null", "new-session", "-d", "-s", session, "-x", "120", "-y", "40",
          "-c", str(tmp_path), command, check=True)
    try:
        mu_L = expected_cells(saturn_mission())["result-A-mu_L"]
        pane = _wait_for(session, mu_L)
        assert "Powerplant specific mass" in pane and "μL" in pane
        # focus starts on the first cell; Tab to the duration (third field) and retype it
        _type(session, "Tab", "Tab")
        _wait_for(session, "Total duration T = T_D")  # the message line: focus has arrived
        _type(session, "1", "5", "0", "0", "Enter")
        mission = saturn_mission()
        mission["mission"]["duration_days"] = 1500.0
        _wait_for(session, expected_cells(mission)["result-A-mu_L"])
        # a bad value: marked, results stale, nothing crashes
        _type(session, "BSpace", "BSpace", "BSpace", "BSpace", "x")
        _wait_for(session, "STALE")
        _type(session, "Escape")
        _wait_for(session, expected_cells(mission)["result-A-mu_L"])
        assert "STALE" not in _tmux("capture-pane", "-p", "-t", session)
        # save with ctrl+s, then quit with ctrl+q (nothing unsaved: no question)
        _tmux("send-keys", "-t", session, "C-s")
        deadline = time.monotonic() + 10
        while "1500" not in work.read_text() and time.monotonic() < deadline:
            time.sleep(0.1)
        assert "1500" in work.read_text()
        assert bridge.load_mission(work)["mission"]["duration_days"] == 1500.0
        _tmux("send-keys", "-t", session, "C-q")
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline:
            if subprocess.run(["tmux", "-L", SOCKET, "has-session", "-t", session],
                              capture_output=True).returncode != 0:
                break
            time.sleep(0.1)
        else:
            raise AssertionError("the app did not quit on ctrl+q")
    finally:
        _tmux("kill-server")
