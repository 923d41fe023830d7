"""Random key sequences in the app on every screen (issue 11): no crash, no stuck worker.

Each case opens the app on a copy of the Saturn test mission (in a temporary folder, which
is also the working directory, so Save/Export dialogs write there), goes to one screen and
plays a seeded random sequence: single keys through Pilot, bursts sent straight to the
driver without waiting (a fast typist or a paste), F-keys, the command palette, Select
overlays, PageUp/PageDown, dialogs, and theme changes. After the sequence every worker must
finish within :data:`WORKER_SECONDS`.

Sizes: one sequence per screen in CI; ``LOWTHRUST_FUZZ_EXAMPLES=N`` plays N per screen
(``benchmarks/fuzz.py --count N``). A failure names its seed: ``FUZZ_APP_SEED=S`` replays it.
``LOWTHRUST_FUZZ_APP_BATCH=B`` (``benchmarks/fuzz.py --app-batch B``) plays up to B sequences
in one app, reset between them (screens popped, the mission file copied again and reopened,
the theme back to the default), instead of starting the app for each: the start-up is most
of a short sequence's cost. A failure in a batch names the seeds played before it in that
app; ``FUZZ_APP_SEED=S1,S2,...`` replays them in one app.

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

from lowthrust_tui.app.screens.calculators import CALCULATORS  # noqa: E402
from tests.app.conftest import SATURN, pilot_test  # noqa: E402

from .rule import EXAMPLES, tally  # noqa: E402

WORKER_SECONDS = 30.0
SIZE = (120, 40)
LENGTH = 40 if EXAMPLES else 16  # keys per sequence: short in CI, as reported for releases

#: (screen name, keys that reach it from the sizing screen)
START_SCREENS = [
    ("sizing", []), ("plots", ["f6"]), ("tables", ["f7"]), ("calculators", ["f8"]),
    ("help", ["f1"]),
    *[(f"calculator-{i}", ["f8", str(i)]) for i in range(1, len(CALCULATORS) + 1)],
]
#: sequences played in one app between resets (1: a fresh app for each, as in CI)
BATCH = max(1, int(os.environ.get("LOWTHRUST_FUZZ_APP_BATCH", "1")))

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


class SequenceFailed(Exception):
    """A sequence of a batch crashed the app or left a worker running."""

    def __init__(self, index: int, error: BaseException):
        super().__init__(f"{type(error).__name__}: {error}")
        self.index, self.error = index, error


async def _reset(app, pilot, mission: Path) -> None:
    """Back to the state of a fresh app: every mode's screens closed, the sizing screen,
    the mission as shipped."""
    for mode in [app.current_mode, *(m for m in list(app._screen_stacks)
                                      if m != app.current_mode)]:
        if len(app._screen_stacks.get(mode, ())) > 1:
            await app.switch_mode(mode)
            while len(app.screen_stack) > 1:
                app.pop_screen()
                await pilot.pause()
    await app.switch_mode("sizing")
    await pilot.pause()
    shutil.copy(SATURN, mission)
    app.open_path(mission)
    app.theme = THEMES[0]
    await pilot.pause()


async def _settle(app, pilot) -> None:
    """Wait for every worker; AssertionError if one is still running after WORKER_SECONDS."""
    try:
        await asyncio.wait_for(app.workers.wait_for_complete(), WORKER_SECONDS)
    except TimeoutError:
        running = [w.name for w in app.workers if w.is_running]
        raise AssertionError(f"workers still running after {WORKER_SECONDS} s: "
                             f"{running}") from None
    except Exception:  # noqa: BLE001 - a cancelled worker is fine
        pass
    await pilot.pause()


async def play_batch(tmp_path: Path, start: list[str], batch) -> int:
    """Play several sequences in one app, reset between; returns how many were played
    (fewer when one quits the app). Raises :class:`SequenceFailed` for the first crash or
    stuck worker."""
    from lowthrust_tui.app import LowThrustApp

    mission = tmp_path / "saturn.toml"
    shutil.copy(SATURN, mission)
    app = LowThrustApp(mission)
    index = 0
    try:
        async with app.run_test(size=SIZE) as pilot:
            await pilot.pause()
            for index, steps in enumerate(batch):
                if not app.is_running:
                    return index
                if index:
                    await _reset(app, pilot, mission)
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
                    await _settle(app, pilot)
    except SequenceFailed:
        raise
    except Exception as exc:  # noqa: BLE001 - the app's or the worker check's
        raise SequenceFailed(index, exc) from exc
    return len(batch)


async def play(tmp_path: Path, start: list[str], steps) -> None:
    """Run one sequence in a fresh app; raise what the app raised, or AssertionError for a
    stuck worker."""
    try:
        await play_batch(tmp_path, start, [steps])
    except SequenceFailed as failed:
        raise failed.error from None


def _log(name: str, seed: int, steps, outcome: str) -> None:
    """One line per sequence to ``$LOWTHRUST_FUZZ_LOG`` (long runs report as they go)."""
    path = os.environ.get("LOWTHRUST_FUZZ_LOG")
    if path:
        keys = sum(len(k) for _, k in steps)
        with open(path, "a", encoding="utf-8") as handle:
            handle.write(f"{name}\t{seed}\t{keys}\t{outcome}\n")


def seeds(name: str) -> list[int]:
    if os.environ.get("FUZZ_APP_SEED"):
        return [int(x) for x in os.environ["FUZZ_APP_SEED"].split(",")]
    base = sum(ord(c) * 31 ** i for i, c in enumerate(name)) % 100_000
    return [base * 1000 + i for i in range(EXAMPLES or 1)]


@pytest.mark.parametrize("name, start", START_SCREENS, ids=[n for n, _ in START_SCREENS])
def test_random_keys_do_not_crash_the_app(tmp_path, monkeypatch, name, start):
    monkeypatch.chdir(tmp_path)
    todo = seeds(name)
    batch = len(todo) if os.environ.get("FUZZ_APP_SEED") else BATCH
    while todo:
        group = todo[:batch]
        steps = [sequence(seed, LENGTH) for seed in group]
        try:
            played = asyncio.run(play_batch(tmp_path, start, steps))
        except SequenceFailed as failed:
            seed, before = group[failed.index], group[:failed.index]
            _tally(steps[:failed.index + 1])
            _log(name, seed, steps[failed.index], f"CRASH {failed}")
            replay = ",".join(map(str, [*before, seed]))
            raise AssertionError(f"seed {seed} on {name}: {failed}\n"
                                 f"replay: FUZZ_APP_SEED={replay}\n"
                                 f"steps: {steps[failed.index]}") from failed.error
        played = max(played, 1)  # a sequence that quit the app still counts
        _tally(steps[:played])
        for seed, st in zip(group[:played], steps[:played], strict=True):
            _log(name, seed, st, "ok")
        todo = todo[played:]


def _tally(batch) -> None:
    for steps in batch:
        tally("app-sequences")
        tally("app-keys", sum(len(keys) for _, keys in steps))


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


def test_defect_3_tables_switching_tabs_forever(tmp_path, monkeypatch):
    """Found at release size (calculators, seeds 14961000-1): the tables' tabs switched
    back and forth forever, the app frozen at 100 % CPU, after F7 and tab keys arrived in
    one burst (two stale "a pane's widget took focus" messages in flight). Replayed as the
    fuzz played it: both sequences, fresh apps, one settings folder; bounded in time."""
    monkeypatch.chdir(tmp_path)

    async def both() -> None:
        for seed in (14961000, 14961001):
            await play(tmp_path, ["f8"], sequence(seed, 40))  # release length

    async def bounded() -> None:
        await asyncio.wait_for(both(), 60)

    asyncio.run(bounded())
