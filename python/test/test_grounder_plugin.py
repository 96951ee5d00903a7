"""The `python` grounder plugin under the `strata` program (run, train, eval, bench grounding)
and through the module: user exceptions name file:line, malformed hypotheses are refused."""

import json
import os
import textwrap

import pytest
import strata
from conftest import EXAMPLE_DIR, cli_json_lines, corpus_dir, run_cli, write_world

EXAMPLE_PARAMS = f"module=bow_grounder,class=BagOfWordsGrounder,path={EXAMPLE_DIR}"


def line_of(path, text):
    """The 1-based line of `path` holding `text`."""
    return next(n for n, line in enumerate(path.read_text().splitlines(), 1) if text in line)


def user_grounder(folder, ground_body, extra=""):
    """A module in `folder` whose ground() runs `ground_body`; returns its world. Each folder's
    module has its own name: a process imports a module once."""
    module = "user_" + "".join(c if c.isalnum() else "_" for c in folder.name)
    source = textwrap.dedent('''\
        class UserGrounder:
            def train(self, examples, options):
                self.count = len(examples)

            def save(self, path):
                open(path, "w").write("model")

            def load(self, path):
                self.count = 0

            def ground(self, text, world, k):
        ''') + textwrap.indent(textwrap.dedent(ground_body), " " * 8) + extra
    (folder / f"{module}.py").write_text(source)
    (folder / "user.model").write_text("model")
    return write_world(folder, f"  bow: {{plugin: python, module: {module}, "
                               f"class: UserGrounder, path: {folder}, "
                               f"model: {folder / 'user.model'}}}")


def test_strata_run_executes_a_command_with_the_python_grounder(bow_world):
    [report] = cli_json_lines("run", bow_world, "--command", "take the chair to the blue room",
                              "--json")
    assert report["reached"], report
    assert report["grounding"]["lifted"] == "blockInRegion block0 roomIsBlue"
    assert report["goal"]["grounded"] == "blockInRegion block0 room2"


def test_a_sequence_reading_shows_every_goal_in_the_grounding(tmp_path):
    world = strata.World(str(user_grounder(tmp_path, '''\
        return [{"level": "L2", "label": "agentInRegion agent0 roomIsRed", "probability": 0.9,
                 "then": [("L0", "goNorth"), ("L0", "goNorth")]},
                ("L2", "agentInRegion agent0 roomIsRed", 0.1)]
        ''')))
    reading = world.grounding("go to the red room, then go north twice", k=2)
    goals = [(goal["level"], goal["lifted"]) for goal in reading["goals"]]
    assert goals == [("L2", "agentInRegion agent0 roomIsRed"), ("L0", "goNorth"), ("L0", "goNorth")]
    assert reading["alternatives"][0]["then"] == [{"level": "L0", "lifted": "goNorth"}] * 2
    assert "then" not in reading["alternatives"][1]
    best = world.ground("go to the red room, then go north twice", k=1)[0]
    assert best.then == [("L0", "goNorth")] * 2 and repr(best).count("goNorth") == 2


def test_strata_train_writes_a_model_the_world_then_loads(tmp_path):
    model = tmp_path / "trained.model"
    run_cli("train", "--grounder", "python", "--params", EXAMPLE_PARAMS, "--out", model, "--quiet")
    assert model.stat().st_size > 0 and not (tmp_path / "trained.model.partial").exists()
    world = write_world(tmp_path, f"  bow: {{plugin: python, module: bow_grounder, "
                                  f"class: BagOfWordsGrounder, path: {EXAMPLE_DIR}, "
                                  f"model: {model}}}")
    reading = strata.World(str(world), train_missing_model=False).grounding("go to the red room")
    assert reading["lifted"] == "agentInRegion agent0 roomIsRed"


def test_strata_eval_paper_protocol_reaches_85_percent_level_accuracy():
    corpus = corpus_dir()
    if corpus is None:
        pytest.skip("the paper corpus is absent (set STRATA_CORPUS): no paper protocol")
    if os.environ.get("STRATA_SANITIZED") == "1":
        pytest.skip("accuracy floors run in the release build: ten folds take minutes under the "
                    "sanitizers, as the other paper-protocol floors do")
    [result] = [json.loads(run_cli("eval", "--grounder", "python", "--params", EXAMPLE_PARAMS,
                                   "--protocol", "paper", "--trials", "1", "--corpus", corpus,
                                   "--quiet", "--json").stdout)]
    print(f"bow_grounder, paper protocol, 1 trial: level {result['level_accuracy']:.2f} %, "
          f"reward {result['reward_accuracy']:.2f} %, wall {result['wall_s']:.1f} s")
    assert len(result["trials"][0]["folds"]) == 10
    assert result["level_accuracy"] >= 85.0


def test_strata_bench_grounding_runs_the_python_grounder():
    if corpus_dir() is None:
        pytest.skip("the paper corpus is absent (set STRATA_CORPUS)")
    out = json.loads(run_cli("bench", "grounding", "--grounder", "python", "--params",
                             EXAMPLE_PARAMS, "--queries", "50", "--no-cv", "--quiet",
                             "--json").stdout)
    assert out["grounder"] == "python" and out["queries"] == 50
    assert 0.0 < out["ground_p50_ms"] <= out["ground_max_ms"] and out["train_s"] > 0.0


def test_an_exception_in_ground_names_the_file_and_line(tmp_path):
    world = user_grounder(tmp_path, 'raise ValueError("no idea what " + text + " means")\n')
    cli = run_cli("run", world, "--command", "go north", check=False)
    assert cli.returncode not in (0, -6, -11, 134, 139), cli.stderr  # an error, not a crash
    [source] = tmp_path.glob("user_*.py")
    where = f"{source}:{line_of(source, 'raise ValueError')}"
    assert "ValueError: no idea what go north means" in cli.stderr and where in cli.stderr
    with pytest.raises(strata.Error, match=f"ground\\(\\) raised ValueError.*{where}"):
        strata.World(str(world)).ground("go north")


def test_a_syntax_error_in_the_module_names_the_file_and_line(tmp_path):
    world = user_grounder(tmp_path, "return []\n", extra="\ndef broken(:\n")
    with pytest.raises(strata.PluginLoadError) as raised:
        strata.World(str(world)).ground("go north")
    assert "SyntaxError" in str(raised.value)
    [source] = tmp_path.glob("user_*.py")
    assert f"{source}:{line_of(source, 'def broken')}" in str(raised.value)


@pytest.mark.parametrize("returned, complaint", [
    ('[("L2", "agentInRegion agent0 roomIsRed", 1.5)]', "probability 1.5 is outside [0, 1]"),
    ('[("L2", "agentInRegion agent0 roomIsRed", "high")]', "probability 'high' is not a number"),
    ('[("L7", "agentInRegion agent0 roomIsRed", 0.5)]', "level 'L7' is not one of"),
    ('[("L2", "flyTo agent0 moon", 0.5)]', "label 'flyTo agent0 moon' is not a goal of this "
                                           "world at L2"),
    ('[("L2", "agentInRegion agent0 roomIsPurple", 0.5)]', "roomIsPurple"),
    ('[("L2", 42, 0.5)]', "label 42 is not a str"),
    ('[{"level": "L2", "label": "agentInRegion agent0 roomIsRed"}]', "lacks a level, label or "
                                                                      "probability"),
    ('"agentInRegion agent0 roomIsRed"', "expected a list of hypotheses"),
])
def test_malformed_hypotheses_are_refused_with_a_message(tmp_path, returned, complaint):
    world = user_grounder(tmp_path, f"return {returned}\n")
    cli = run_cli("run", world, "--command", "go to the red room", check=False)
    assert cli.returncode not in (0, -6, -11, 134, 139), cli.stderr
    assert complaint in cli.stderr
    with pytest.raises(strata.Error, match="malformed hypothesis|expected a list"):
        strata.World(str(world)).ground("go to the red room")


def test_well_formed_user_readings_and_refusals_reach_the_session(tmp_path):
    world = user_grounder(tmp_path, textwrap.dedent('''\
        if "moon" in text:
            return {"refusal": "no moon here"}
        return [{"level": "L2", "label": "agentInRegion agent0 roomIsRed", "probability": 0.25},
                ("L1", "agentInRegion agent0 roomIsGreen", 0.75,
                 [("L0", "goNorth")])][:k]
        '''))
    session = strata.World(str(world))
    best, second = session.ground("anything", k=2)
    assert (best.level, best.label, best.probability) == ("L1", "agentInRegion agent0 roomIsGreen",
                                                          0.75)
    assert best.then == [("L0", "goNorth")] and second.probability == 0.25
    refused = session.grounding("fly to the moon")
    assert refused["refused"] and "no moon here" in refused["message"]
