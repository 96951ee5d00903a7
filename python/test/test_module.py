"""The `strata` Python module: worlds, grounding, runs, stepping, errors, threads, eval and the
C++ round trip (the same report as `strata run --json` / `strata eval --json`)."""

import json
import os
import pathlib
import subprocess
import sys
import threading

import pytest
import strata
from conftest import EXAMPLE_DIR, SOURCE_DIR, cli_json_lines, corpus_dir, run_cli

GOAL = "L2 blockInRegion block0 roomIsBlue"
TIMINGS = {"wall_s", "plan_ms", "execute_ms", "ground_ms", "sim_s", "train_s", "ground_s"}


def without_timings(value):
    """A report with its wall-clock figures removed (they differ between any two runs)."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if k not in TIMINGS}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def test_bad_world_file_raises_config_error_with_the_cli_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    text = (SOURCE_DIR / "worlds" / "cleanup.yaml").read_text()
    bad.write_text(text.replace("agent: {name: agent0, x: 6, y: 6, facing: south}",
                                "agent: {name: agent0, x: 6, y: 6, facing: sideways}"))
    with pytest.raises(strata.ConfigError) as raised:
        strata.World(str(bad))
    message = str(raised.value)
    assert f"{bad}:" in message and "sideways" in message
    cli = run_cli("run", bad, "--goal", GOAL, check=False)
    assert cli.returncode != 0 and message in cli.stderr


def test_missing_world_file_is_a_config_error(tmp_path):
    with pytest.raises(strata.ConfigError, match="nowhere.yaml"):
        strata.World(str(tmp_path / "nowhere.yaml"))


def test_plugins_lists_the_python_grounder(world):
    plugins = world.plugins()
    names = {(p["kind"], p["name"]) for p in plugins}
    assert ("grounder", "python") in names and ("planner", "amdp") in names
    assert all(pathlib.Path(p["path"]).exists() for p in plugins)


def test_ground_returns_k_typed_hypotheses_best_first(world):
    hypotheses = world.ground("take the chair to the blue room", k=3)
    assert 1 <= len(hypotheses) <= 3
    assert all(isinstance(h, strata.Hypothesis) for h in hypotheses)
    assert all(0.0 <= h.probability <= 1.0 and h.level in ("L0", "L1", "L2") for h in hypotheses)
    probabilities = [h.probability for h in hypotheses]
    assert probabilities == sorted(probabilities, reverse=True)
    assert hypotheses[0].label == "blockInRegion block0 roomIsBlue"
    assert hypotheses[0].goal == f"{hypotheses[0].level} blockInRegion block0 roomIsBlue"
    with pytest.raises(ValueError, match="k must be"):
        world.ground("go north", k=0)


def test_grounding_reports_the_bound_goal(world):
    reading = world.grounding("go to the green room")
    assert reading["lifted"] == "agentInRegion agent0 roomIsGreen"
    assert reading["grounded"] == "agentInRegion agent0 room1"
    assert reading["accepted"] and not reading["refused"] and reading["ground_ms"] >= 0.0


def test_run_goal_gives_the_report_of_strata_run_json(world, bow_world):
    world.reset()
    report = world.run(goal=GOAL, planner="base")
    world.reset()
    cli = cli_json_lines("run", bow_world, "--goal", GOAL, "--planner", "base", "--json")
    assert len(cli) == 1
    assert report["reached"] and report["goal"]["grounded"] == "blockInRegion block0 room2"
    assert report["actions"] and report["final_state"] != "" and report["failure"] is None \
        if "failure" in report else True
    assert without_timings(report) == without_timings(cli[0])


def test_run_command_grounds_plans_and_executes(world):
    world.reset()
    report = world.run(command="go to the green room")
    world.reset()
    assert report["reached"], report
    assert report["grounding"]["lifted"] == "agentInRegion agent0 roomIsGreen"
    assert report["input"] == "go to the green room" and report["steps"] == len(report["actions"])


def test_run_refuses_a_bad_goal_with_a_typed_failure(world):
    report = world.run(goal="L2 flyTo agent0 moon")
    assert report["rejected"] and not report["reached"]
    assert report["failure"]["kind"] == "bad_input" and "flyTo" in report["failure"]["detail"]
    with pytest.raises(ValueError, match="exactly one"):
        world.run(goal=GOAL, command="go north")


def test_state_step_and_reset(world):
    world.reset()
    start = world.state()
    assert start["agent"] == {"x": 6, "y": 6, "facing": "south"}
    assert start["blocks"] == [{"name": "block0", "x": 2, "y": 2}]
    moved = world.step("north")
    assert moved["ok"] and moved["failure"] is None and moved["state"]["agent"]["y"] == 7
    assert world.state()["agent"]["y"] == 7
    # The session binds against the stepped state: from (6,7) the agent is already in room2.
    assert len(world.trajectory()) >= 2
    with pytest.raises(ValueError, match="this body executes north, south, east, west"):
        world.step("forward")
    world.reset()
    assert world.state() == start


def test_two_threads_ground_at_once(world):
    texts = ["take the chair to the blue room", "go to the green room", "go north"] * 10
    expected = [[(h.level, h.label) for h in world.ground(t, k=2)] for t in texts]
    results, errors = {}, []

    def ground_all(name):
        try:
            results[name] = [[(h.level, h.label) for h in world.ground(t, k=2)] for t in texts]
        except Exception as error:  # reported below
            errors.append(error)

    threads = [threading.Thread(target=ground_all, args=(n,)) for n in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert not errors and results[0] == expected and results[1] == expected


def test_eval_gives_the_numbers_of_strata_eval_json():
    corpus = corpus_dir()
    if corpus is None:
        pytest.skip("the paper corpus is absent (set STRATA_CORPUS): no cross-validation")
    params = {"module": "bow_grounder", "class": "BagOfWordsGrounder", "path": str(EXAMPLE_DIR)}
    python = strata.eval("python", corpus=str(corpus), trials=1, folds=1, params=params)
    cli = json.loads(run_cli("eval", "--grounder", "python", "--corpus", corpus, "--trials", "1",
                             "--folds", "1", "--quiet", "--json", "--params",
                             ",".join(f"{k}={v}" for k, v in params.items())).stdout)
    assert python["unit"] == "percent" and python["grounder"] == "python"
    assert without_timings(python) == without_timings(cli)
    with pytest.raises(strata.ParameterError, match="has no parameter 'colour'"):
        strata.eval("python", params={"colour": "red"})
    with pytest.raises(strata.PluginLoadError, match="no_such_grounder"):
        strata.eval("no_such_grounder")


def test_installed_module_imports_and_finds_its_plugins(tmp_path):
    build_dir = pathlib.Path(strata.__file__).parents[1]
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", str(build_dir), "--prefix", str(prefix)],
                   check=True, capture_output=True, timeout=600)
    installed = list(prefix.glob("lib/python3*/*-packages/strata*.so"))
    assert len(installed) == 1 and installed[0].with_name("strata.pyi").exists()
    environment = {k: v for k, v in os.environ.items() if k != "STRATA_PLUGIN_PATH"}
    environment["PYTHONPATH"] = str(installed[0].parent)
    script = ("import strata, sys; w = strata.World(sys.argv[1]); "
              "print(strata.__file__); "
              "print([p['path'] for p in w.plugins() if p['name'] == 'grid'][0]); "
              "print(w.run(goal='L0 goNorth')['reached'])")
    out = subprocess.run([sys.executable, "-c", script,
                          str(prefix / "share" / "strata" / "worlds" / "cleanup.yaml")],
                         env=environment, cwd=tmp_path, capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stderr
    module_file, grid_plugin, reached = out.stdout.split("\n")[:3]
    assert module_file.startswith(str(prefix)) and grid_plugin.startswith(str(prefix))
    assert reached == "True"


def test_the_readme_script_plots_the_trajectory_to_a_png(tmp_path, bow_world):
    pytest.importorskip("matplotlib", reason="python3-matplotlib is not installed")
    png = tmp_path / "trajectory.png"
    out = subprocess.run([sys.executable, str(EXAMPLE_DIR / "plot_run.py"), str(bow_world),
                          str(png)], capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    assert "reached in" in out.stdout and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
