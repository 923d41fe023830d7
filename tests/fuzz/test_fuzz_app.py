"""Random key sequences in the app on every screen (issue 11): no crash, no stuck worker.

Each case opens the app on a copy of the Saturn test mission (in a temporary folder, which
is also the working directory, so Save/Export dialogs write there), goes to one screen and
plays a seeded random sequence: single keys through Pilot, bursts sent straight to the
driver without waiting (a fast typist or a paste), F-keys, the command palette, Select
overlays, PageUp/PageDown, dialogs, and theme changes. After the sequence every worker must
finish within :data:`WORKER_SECONDS`.

Sizes: one sequence per screen in CI; ``LOWTHRUST_FUZZ_EXAMPLES=N`` plays N per screen
(``benchmarks/fuzz.py --count N``). A failure names its seed: ``FUZZ_APP_SEED=S`` replays it.

Every crash fails the test, with its seed. Defects 1 and 2 of issue 11 (an OptionList paged
before layout; a theme change on a calculator with a plot) are fixed; their two cases stay
pinned below as plain regression tests.
"""

from __future__ import annotations

import asyncio
import os
import random
import shutil
from pathlib import Path

import pytest

pytest.importorskip("textual")

from textual import events  # noqa: E402

from tests.app.conftest import SATURN, pilot_test  # noqa: E402

from .rule import EXAMPLES, tally  # noqa: E402

WORKER_SECONDS = 30.0
SIZE = (120, 40)
LENGTH = 40 if EXAMPLES else 16  # keys per sequence: short in CI, as reported for releases

#: (screen name, keys that reach it from the sizing screen)
START_SCREENS = [
    ("sizing", []), ("plots", ["f6"]), ("tables", ["f7"]), ("calculators", ["f8"]),
    ("help", ["f1"]),
    *[(f"calculator-{i}", ["f8", str(i)]) for i in range(1, 7)],
]

TEXT_KEYS = list("0123456789.-eE+x ,") + ["a", "z", "n", "i", "f"]
MOVE_KEYS = ["tab", "shift+tab", "enter", "escape", "up", "down", "left", "right",
             "pageup", "pagedown", "home", "end", "backspace", "delete", "space"]
APP_KEYS = ["f1", "f5", "f6", "f7", "f8", "ctrl+p", "ctrl+s", "f3", "ctrl+o", "ctrl+r",
            "ctrl+y", "ctrl+g", "1", "2", "3", "4", "5", "6"]
THEMES = ["textual-dark", "textual-light", "nord", "gruvbox", "monokai", "dracula"]


def sequence(seed: int, length: int = 40) -> list[tuple[str, list[str]]]:
    """A seeded list of steps: ("press", [key]), ("burst", [keys...]) or ("theme", [name])."""
    rng = random.Random(seed)
    steps = []
    while sum(len(keys) for _, keys in steps) < length:
        kind = rng.choices(["press", "burst", "theme"], weights=[6, 3, 1])[0]
        pool = rng.choices([TEXT_KEYS, MOVE_KEYS, APP_KEYS], weights=[4, 4, 2])[0]
        if kind == "theme":
            steps.append(("theme", [rng.choice(THEMES)]))
        elif kind == "burst":
            steps.append(("burst", [rng.choice(rng.choice([TEXT_KEYS, MOVE_KEYS, APP_KEYS]))
                                    for _ in range(rng.randint(3, 12))]))
        else:
            steps.append(("press", [rng.choice(pool)]))
    return steps


def _send_burst(app, keys: list[str]) -> None:
    """Keys straight to the driver, as a terminal delivers a paste: no waiting between."""
    from textual.app import _character_to_key  # noqa: PLC0415

    for key in keys:
        if len(key) == 1 and not key.isalnum():
            key = _character_to_key(key)
        char = {"space": " "}.get(key, key if len(key) == 1 else None)
        if char is None and len(key) == 1:
            char = key
        if key in ("full_stop", "minus", "plus", "comma"):
            char = {"full_stop": ".", "minus": "-", "plus": "+", "comma": ","}[key]
        event = events.Key(key, char)
        event.set_sender(app)
        app._driver.send_message(event)


async def play(tmp_path: Path, start: list[str], steps) -> None:
    """Run one sequence; raise what the app raised, or AssertionError for a stuck worker."""
    from lowthrust_tui.app import LowThrustApp

    mission = tmp_path / "saturn.toml"
    shutil.copy(SATURN, mission)
    app = LowThrustApp(mission)
    async with app.run_test(size=SIZE) as pilot:
        await pilot.pause()
        for key in start:
            await pilot.press(key)
            await pilot.pause()
        for kind, keys in steps:
            if not app.is_running:
                break
            if kind == "theme":
                app.theme = keys[0]
            elif kind == "burst":
                _send_burst(app, keys)
            else:
                await pilot.press(*keys)
            await pilot.pause()
        if app.is_running:
            try:
                await asyncio.wait_for(app.workers.wait_for_complete(), WORKER_SECONDS)
            except TimeoutError:
                running = [w.name for w in app.workers if w.is_running]
                raise AssertionError(f"workers still running after {WORKER_SECONDS} s: "
                                     f"{running}") from None
            except Exception:  # noqa: BLE001 - a cancelled worker is fine
                pass
            await pilot.pause()


def _log(name: str, seed: int, steps, outcome: str) -> None:
    """One line per sequence to ``$LOWTHRUST_FUZZ_LOG`` (long runs report as they go)."""
    path = os.environ.get("LOWTHRUST_FUZZ_LOG")
    if path:
        keys = sum(len(k) for _, k in steps)
        with open(path, "a", encoding="utf-8") as handle:
            handle.write(f"{name}\t{seed}\t{keys}\t{outcome}\n")


def seeds(name: str) -> list[int]:
    if os.environ.get("FUZZ_APP_SEED"):
        return [int(os.environ["FUZZ_APP_SEED"])]
    base = sum(ord(c) * 31 ** i for i, c in enumerate(name)) % 100_000
    return [base * 1000 + i for i in range(EXAMPLES or 1)]


@pytest.mark.parametrize("name, start", START_SCREENS, ids=[n for n, _ in START_SCREENS])
def test_random_keys_do_not_crash_the_app(tmp_path, monkeypatch, name, start):
    monkeypatch.chdir(tmp_path)
    for seed in seeds(name):
        steps = sequence(seed, LENGTH)
        tally("app-sequences")
        tally("app-keys", sum(len(keys) for _, keys in steps))
        try:
            asyncio.run(play(tmp_path, start, steps))
        except Exception as exc:  # noqa: BLE001 - that is the finding
            _log(name, seed, steps, f"CRASH {type(exc).__name__}: {exc}")
            raise AssertionError(f"seed {seed} on {name}: {type(exc).__name__}: {exc}\n"
                                 f"steps: {steps}") from exc
        _log(name, seed, steps, "ok")


# --- the two crashes issue 11 named, pinned (defects 1 and 2, fixed) ----------------------

@pilot_test
async def test_defect_1_palette_then_pagedown():
    from lowthrust_tui.app import LowThrustApp

    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await pilot.pause()
        _send_burst(app, ["ctrl+p", "pagedown"])
        await pilot.pause()
        await pilot.pause()


@pilot_test
async def test_defect_2_theme_change_on_the_spirals_calculator():
    from lowthrust_tui.app import LowThrustApp

    app = LowThrustApp(SATURN)
    async with app.run_test(size=SIZE) as pilot:
        await pilot.pause()
        await pilot.press("f8", "1")
        await pilot.pause()
        app.theme = "textual-light"
        await pilot.pause()
        await pilot.pause()
