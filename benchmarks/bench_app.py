"""App figures (not pass/fail): cold start to first frame, and edit-to-repaint latency.

Run from the repository root::

    python benchmarks/bench_app.py

* cold start: a fresh interpreter, ``LowThrustApp(file).run(headless=True)``, timed from
  process launch to the first frame holding the form (the sizing screen's
  ``call_after_refresh`` hook, ``first_solve``) and to the first frame with results on it;
  also whether scipy/plotext were imported by the first frame.
* edit latency: in one running app (``run_test``, 120x40), insert one character into the
  αw cell as a keystroke does and time until the μL result cell holds the new number and
  the next frame has been written (``App._display``); for the closed-form GM path and for
  the iterative AM path (debounced). Pilot's own press/pause waits (~50-80 ms each) are
  kept out of the figure on purpose.
"""

from __future__ import annotations

import asyncio
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MISSION = ROOT / "tests" / "app" / "data" / "saturn.toml"

CHILD = r"""
import json, sys, time
t_import = time.time()
from lowthrust_tui.app import LowThrustApp
t_imported = time.time()
marks = {}

class Timed(LowThrustApp):
    def first_solve(self):
        # called by the sizing screen after its first paint: the first frame with the form
        if "first_frame" not in marks:
            marks["first_frame"] = time.time()
            marks["scipy_at_first_frame"] = "scipy.optimize" in sys.modules
            marks["plotext_at_first_frame"] = "plotext" in sys.modules
            self.set_interval(0.005, self._results)
        super().first_solve()
    def _results(self):
        if self.report is not None and "results" not in marks:
            def done():
                marks["results"] = time.time()
                self.exit()
            marks["results"] = 0
            self.call_after_refresh(done)

Timed(sys.argv[1]).run(headless=True, size=(120, 40))
marks["import_app_s"] = t_imported - t_import
print("MARKS" + json.dumps(marks))
"""


def cold_start(runs: int = 5) -> None:
    firsts, results, imports = [], [], []
    flags = {}
    for _ in range(runs):
        start = time.time()
        out = subprocess.run([sys.executable, "-c", CHILD, str(MISSION)], cwd=ROOT,
                             capture_output=True, text=True, env={"PYTHONPATH": str(ROOT),
                                                                  "PATH": "/usr/bin:/bin"})
        line = next((ln for ln in out.stdout.splitlines() if ln.startswith("MARKS")), None)
        if line is None:
            print("child failed:", out.stderr[-2000:])
            return
        marks = json.loads(line[5:])
        firsts.append(marks["first_frame"] - start)
        results.append(marks["results"] - start)
        imports.append(marks["import_app_s"])
        flags = {k: v for k, v in marks.items() if k.endswith("at_first_frame")}
    print(f"cold start to first frame:        median {statistics.median(firsts):.3f} s "
          f"(min {min(firsts):.3f}, max {max(firsts):.3f}, {runs} runs)")
    print(f"cold start to first results:      median {statistics.median(results):.3f} s")
    print(f"import lowthrust_tui.app:         median {statistics.median(imports):.3f} s")
    print(f"imported before the first frame:  scipy.optimize={flags['scipy_at_first_frame']}"
          f", plotext={flags['plotext_at_first_frame']}")


async def _idle(app, pilot) -> None:
    from textual.worker import WorkerCancelled

    for _ in range(3):
        try:
            await app.workers.wait_for_complete()
        except WorkerCancelled:
            pass
        await pilot.pause()
        await asyncio.sleep(0.15)  # past the debounce of a slow (AM) solve


async def _edit_latency(mean: str, edits: int) -> list[float]:
    from lowthrust_tui.app import LowThrustApp

    app = LowThrustApp(MISSION)
    painted: list[float] = []
    async with app.run_test(size=(120, 40)) as pilot:
        display = app._display

        def timed_display(screen, renderable):  # every frame written to the terminal
            display(screen, renderable)
            painted.append(time.perf_counter())

        app._display = timed_display
        await _idle(app, pilot)
        if mean != "GM":
            app.screen.query_one("#options-mean").value = mean
            await _idle(app, pilot)
        cell = app.screen.query_one("#powerplant-specific_mass_kg_per_kw")
        result = app.screen.query_one("#result-A-mu_L")
        cell.focus()
        await pilot.pause()
        times = []
        for i in range(edits):
            cell.value = "2"
            cell.cursor_position = 1
            await _idle(app, pilot)
            before = str(result.render())
            start = time.perf_counter()
            cell.insert_text_at_cursor(str(i % 9 + 1))  # what a keystroke does: αw = 21..29
            while str(result.render()) == before:
                await asyncio.sleep(0.0002)
            changed = time.perf_counter()
            while not painted or painted[-1] < changed:
                await asyncio.sleep(0.0002)
            times.append(painted[-1] - start)
        return times


def edit_latency(edits: int = 30) -> None:
    for mean in ("GM", "AM"):
        times = asyncio.run(_edit_latency(mean, edits))
        ms = sorted(1000 * t for t in times)
        print(f"edit to repaint ({mean}, {'closed form' if mean == 'GM' else 'iterative'}): "
              f"median {statistics.median(ms):.1f} ms, p90 {ms[int(0.9 * len(ms)) - 1]:.1f} ms,"
              f" max {ms[-1]:.1f} ms ({edits} edits)")


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    cold_start()
    edit_latency()
