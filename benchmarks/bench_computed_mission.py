"""A mission with a computed heliocentric phase: cold, cached in memory, cached on disk.

    python benchmarks/bench_computed_mission.py

Solves the Mars orbiter preset (Earth spiral, computed variable-thrust rendezvous, Mars
capture spiral) three ways in one process, with a fresh temporary cache directory:

- cold: every trip-time node of the computed J_H(T_H) curve solved (the first run ever);
- disk: a second run, memory cleared, nodes read from ``$XDG_CACHE_HOME/lowthrust``
  (a new process on the same machine);
- memory: a third run in the same process (the app re-solving on each keystroke).

Beside them the Table IV-1 path of the Jupiter orbiter preset (the same three-phase split,
no computed phase) for scale, and
the ratio cold / cached. Issue 9 asks for <= 1 s when cached.
"""

from __future__ import annotations

import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def main() -> None:
    os.environ["XDG_CACHE_HOME"] = tempfile.mkdtemp(prefix="lowthrust-bench-")
    from lowthrust_tui import analysis, computed, missionfile

    mars = missionfile.load(missionfile.preset_path("mars-orbiter"))
    jupiter = missionfile.load(missionfile.preset_path("jupiter-orbiter"))

    def timed(fn, repeat=1):
        times = []
        for _ in range(repeat):
            start = time.perf_counter()
            fn()
            times.append(time.perf_counter() - start)
        return min(times), statistics.median(times)

    computed.clear_memory_cache()
    cold, _ = timed(lambda: analysis.solve(mars))

    def from_disk():
        computed.clear_memory_cache()
        analysis.solve(mars)

    disk, disk_med = timed(from_disk, repeat=5)
    memory, memory_med = timed(lambda: analysis.solve(mars), repeat=10)
    table, table_med = timed(lambda: analysis.solve(jupiter), repeat=10)
    curve = computed.computed_curve("earth", "mars", "rendezvous", 150.0, 600.0)
    print(f"Mars orbiter, computed J_H ({curve.T_days.size} trip-time nodes "
          f"{curve.T_min_days:.0f}-{curve.T_max_days:.0f} d):")
    print(f"  cold (solve every node)   {cold * 1e3:9.1f} ms")
    print(f"  cached on disk            {disk * 1e3:9.1f} ms  (median {disk_med * 1e3:.1f})")
    print(f"  cached in memory          {memory * 1e3:9.1f} ms  (median {memory_med * 1e3:.1f})")
    print(f"  Jupiter orbiter, Table IV-1 (same 3-phase split) {table * 1e3:9.1f} ms  "
          f"(median {table_med * 1e3:.1f})")
    print(f"  cold / disk = {cold / disk:.0f}x, cold / memory = {cold / memory:.0f}x")

    # the same mission with the heliocentric phase at constant thrust with optimum coast,
    # sized at the mission's own alpha_w and d (issue 9 item 4)
    constant = {s: dict(v) for s, v in mars.items()}
    constant["heliocentric"]["thrust"] = "constant"
    computed.clear_memory_cache()
    start, cpu = time.perf_counter(), time.process_time()
    analysis.solve(constant)
    ct_cold, ct_cpu = time.perf_counter() - start, time.process_time() - cpu
    ct_mem, _ = timed(lambda: analysis.solve(constant), repeat=5)
    curve = computed.computed_curve("earth", "mars", "rendezvous", 150.0, 600.0,
                                    thrust="constant", alpha_w=20.0, d=20.0)
    print(f"Mars orbiter, constant thrust ({curve.T_days.size} converged nodes, "
          f"{len(curve.failed)} without payload):")
    print(f"  cold                      {ct_cold * 1e3:9.1f} ms  (CPU {ct_cpu * 1e3:.0f} ms; "
          f"{ct_cold / cold:.1f}x the variable-thrust cold run)")
    print(f"  cached in memory          {ct_mem * 1e3:9.1f} ms")


if __name__ == "__main__":
    main()
