"""The fuzz tests at release size: ``python benchmarks/fuzz.py --count N``.

Runs ``tests/fuzz`` with N examples per fuzz test (N key sequences per app screen), the
same seeded, derandomised cases every time for a given N, and prints what was tried and
what failed: cases by area (command-line runs, mission files, app sequences and keys) and
each failing or xfailed test with its first line. ``--only cli|files|app`` narrows it.
``--app-batch B`` plays up to B key sequences in one app, reset between them (the app's
start-up is most of a sequence's cost). ``--real-solver`` runs only
``tests/fuzz/test_fuzz_computed.py``: N mission files with computed heliocentric phases
through the real transfer solver (cold cache), with each run's CPU time reported.
Exit status 1 if anything failed.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


class Outcomes:
    """A pytest plugin that keeps each test's outcome and first message line."""

    def __init__(self):
        self.results: list[tuple[str, str, str]] = []

    def pytest_runtest_logreport(self, report):
        if report.when == "call" or report.outcome != "passed":
            kind = "xfailed" if hasattr(report, "wasxfail") else report.outcome
            if report.when != "call" and kind == "passed":
                return
            message = ""
            if kind == "xfailed":
                message = str(report.wasxfail)
            elif report.failed:
                message = str(report.longrepr).strip().splitlines()[-1][:200]
            self.results.append((report.nodeid, kind, message))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=200,
                        help="examples per fuzz test / sequences per app screen (default 200)")
    parser.add_argument("--only", choices=("cli", "files", "app"), default=None)
    parser.add_argument("--app-batch", type=int, default=1,
                        help="key sequences per app, reset between them (default 1)")
    parser.add_argument("--real-solver", action="store_true",
                        help="computed heliocentric missions through the real solver only")
    args = parser.parse_args(argv)
    os.environ["LOWTHRUST_FUZZ_EXAMPLES"] = str(args.count)
    os.environ["LOWTHRUST_FUZZ_APP_BATCH"] = str(max(1, args.app_batch))
    if args.real_solver:
        os.environ["LOWTHRUST_FUZZ_REAL_SOLVER"] = "1"
    sys.path.insert(0, str(ROOT))
    os.chdir(ROOT)
    import pytest

    from tests.fuzz import rule

    target = "tests/fuzz" if args.only is None else f"tests/fuzz/test_fuzz_{args.only}.py"
    if args.real_solver:
        target = "tests/fuzz/test_fuzz_computed.py"
    plugin = Outcomes()
    start = time.perf_counter()
    pytest.main([target, "-q", "-n", "0", "-p", "no:randomly", "-p", "no:cacheprovider",
                 "--no-header", "-rN"], plugins=[plugin])
    seconds = time.perf_counter() - start
    failed = [r for r in plugin.results if r[1] == "failed"]
    xfailed = [r for r in plugin.results if r[1] == "xfailed"]
    print(f"\nfuzz run: --count {args.count}, {seconds:.0f} s")
    for area, n in sorted(rule.TALLY.items()):
        print(f"  {area:<18} {n:>8}")
    if rule.SECONDS:
        cpu = sorted(t for t, *_ in rule.SECONDS)
        over = sum(t > rule.MAX_SECONDS for t in cpu)
        print(f"  real-solver runs: {len(cpu)}, CPU s median {cpu[len(cpu) // 2]:.1f}, "
              f"max {cpu[-1]:.1f}, over {rule.MAX_SECONDS:g} s: {over}")
        for t, code, target, thrust, err in rule.SECONDS:
            print(f"    {t:7.1f} s  exit {code}  {target} {thrust}  {err}")
    print(f"  tests: {len(plugin.results)}, failed {len(failed)}, xfailed {len(xfailed)}")
    for nodeid, kind, message in failed + xfailed:
        print(f"  {kind.upper()} {nodeid}: {message}")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
