"""The fuzz tests check the layers a hostile input crosses (files, arguments, keys), not the
transfer solver's cost: a mission with a computed heliocentric phase gets the known power law
of :class:`tests.test_computed.FakeSolver` in place of the real solver. A cold computed curve
costs 2 s (variable thrust, Mars) to about a minute (constant thrust, 16 trip times at 2-3 s
each: benchmarks/bench_computed_mission.py), far over the fuzz rule's 5 s per run; the real
solver's own answers and refusals are tested in tests/engine/test_transfers*.py and
tests/test_computed_solver.py. ``LOWTHRUST_FUZZ_REAL_SOLVER=1`` (``benchmarks/fuzz.py
--real-solver``) keeps the real solver, for :mod:`.test_fuzz_computed` at a small count.
"""

from __future__ import annotations

import os

import pytest

from lowthrust_tui import computed
from lowthrust_tui.engine import transfers
from tests.test_computed import FakeSolver

#: keep the real transfer solver (release mode, :mod:`.test_fuzz_computed`)
REAL_SOLVER = os.environ.get("LOWTHRUST_FUZZ_REAL_SOLVER", "") not in ("", "0")


#: the real sweep, for the ``transfer`` command's fuzz (it keeps the sweep's own validation
#: and fit and fakes only the solves: :func:`tests.fuzz.test_fuzz_cli.fast_solves`)
REAL_HELIOCENTRIC_TABLE = transfers.heliocentric_table


@pytest.fixture(autouse=True, scope="package")
def _known_power_law_for_computed_transfers(tmp_path_factory):
    """The stand-in, with a cache directory of its own (its curves must never be read back
    by the tests of the real solver)."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("XDG_CACHE_HOME", str(tmp_path_factory.mktemp("fuzz-cache")))
        if not REAL_SOLVER:
            patch.setattr(transfers, "heliocentric_table", FakeSolver(), raising=False)
        computed.clear_memory_cache()
        yield
    computed.clear_memory_cache()
