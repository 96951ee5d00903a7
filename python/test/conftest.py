"""Shared fixtures: the source tree, the build's `strata` program, the paper corpus (tests that
need it skip with a message where it is absent) and a world with the example Python grounder
whose model is trained once per test session."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("STRATA_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
EXAMPLE_DIR = SOURCE_DIR / "examples" / "python_grounder"
CLI = os.environ.get("STRATA_CLI", "strata")


def corpus_dir():
    corpus = os.environ.get("STRATA_CORPUS")
    return pathlib.Path(corpus) if corpus and (pathlib.Path(corpus) / "L0.en").exists() else None


def run_cli(*args, check=True):
    """Runs the build's `strata` program; returns the finished process (text output)."""
    result = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=900)
    if check and result.returncode != 0:
        raise AssertionError(f"strata {' '.join(map(str, args))} exited {result.returncode}:\n"
                             f"{result.stdout}\n{result.stderr}")
    return result


def cli_json_lines(*args):
    return [json.loads(line) for line in run_cli(*args).stdout.splitlines() if line.strip()]


def write_world(folder, grounder_line):
    """The example world with its `grounders:` entry replaced (the model path made absolute)."""
    text = (EXAMPLE_DIR / "cleanup_bow.yaml").read_text()
    lines = [grounder_line if line.startswith("  bow:") else line for line in text.splitlines()]
    world = pathlib.Path(folder) / "world.yaml"
    world.write_text("\n".join(lines) + "\n")
    return world


@pytest.fixture(scope="session")
def bow_world(tmp_path_factory):
    """A world whose grounder is the example bag-of-words grounder, its model trained once."""
    folder = tmp_path_factory.mktemp("bow_world")
    return write_world(folder, f"  bow: {{plugin: python, module: bow_grounder, "
                               f"class: BagOfWordsGrounder, path: {EXAMPLE_DIR}, "
                               f"model: {folder / 'bow.model'}}}")


@pytest.fixture(scope="session")
def world(bow_world):
    import strata

    return strata.World(str(bow_world))
