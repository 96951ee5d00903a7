"""Benchmark (printed, not asserted on time): what grounding through the Python module costs
above the C++ call. p50 over many calls of the wall time of `World.ground` (Python call, GIL
release, conversion of the hypotheses), minus the p50 of the C++ Session::ground time the
runtime measures itself (`ground_ms`). The constant grounder isolates the overhead; with the
numpy grounder the call's own spread (tens of us) hides it. Run: ctest -R python_benchmark -V."""

import statistics
import time

import strata
from conftest import write_world
from test_grounder_plugin import user_grounder

CALLS = 2000


def overhead_us(world, text):
    for _ in range(100):  # warm up
        world.ground(text, k=5)
    wall, inner = [], []
    for _ in range(CALLS):  # interleaved, so both see the same load
        start = time.perf_counter_ns()
        world.ground(text, k=5)
        wall.append((time.perf_counter_ns() - start) / 1000.0)
        inner.append(world.grounding(text, k=5)["ground_ms"] * 1000.0)
    return statistics.median(wall), statistics.median(inner)


def test_python_module_grounding_overhead_p50(tmp_path, bow_world):
    constant = user_grounder(tmp_path, 'return [("L2", "agentInRegion agent0 roomIsRed", 0.9)]\n')
    for name, world_file in (("constant reading", constant), ("bow_grounder", bow_world)):
        world = strata.World(str(world_file))
        wall, inner = overhead_us(world, "take the chair to the blue room")
        print(f"\n{name}: World.ground p50 {wall:.1f} us, C++ Session::ground p50 {inner:.1f} us,"
              f" module overhead p50 {wall - inner:.1f} us ({CALLS} calls)")
        assert wall > 0.0 and inner > 0.0
