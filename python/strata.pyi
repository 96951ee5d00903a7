"""Strata from Python: worlds, grounding, runs and grounder evaluations.

Type stub of the compiled module (python/src/); the docstrings there say the same.
"""

from typing import Any, Optional

class Error(RuntimeError):
    """A Strata failure (a plugin's error, a run that cannot start)."""

class ConfigError(Error):
    """A world file problem: 'file:line: key: what was wrong'."""

class PluginLoadError(Error):
    """A plugin that cannot be found, loaded or configured."""

class ParameterError(Error):
    """A plugin parameter missing or out of range."""

class GoalSyntaxError(Error):
    """A formal goal that does not parse."""

class BindError(Error):
    """A goal naming something this world lacks."""

class CorpusError(Error):
    """A corpus folder that cannot be read."""

class ModelFileError(Error):
    """A grounder model file that cannot be read."""

class Hypothesis:
    """One reading of a command."""

    @property
    def level(self) -> str:
        """'L0', 'L1' or 'L2'."""
    @property
    def label(self) -> str:
        """The lifted goal, e.g. 'blockInRegion block0 roomIsBlue'."""
    @property
    def probability(self) -> float:
        """In [0, 1]."""
    @property
    def then(self) -> list[tuple[str, str]]:
        """Further goals of a sequence, as (level, label) pairs."""
    @property
    def goal(self) -> str:
        """The first goal as `strata run --goal` takes it."""

class World:
    """A world file with its plugins instantiated (body, planners, grounder)."""

    def __init__(
        self,
        path: str,
        *,
        grounder: str = "",
        body: str = "",
        corpus: str = "",
        train_missing_model: bool = True,
    ) -> None: ...
    def plugins(self) -> list[dict[str, str]]:
        """Every plugin found: kind, name, version, description, path."""
    def ground(self, text: str, k: int = 5) -> list[Hypothesis]:
        """The grounder's top k readings of text in the current state, best first."""
    def grounding(self, text: str, k: int = 5) -> dict[str, Any]:
        """The whole reading: goal, grounded, goals (the chosen reading's goals in order),
        probability, accepted, refused, message, alternatives (a sequence's later goals in
        'then'), ground_ms."""
    def run(
        self,
        *,
        command: Optional[str] = None,
        goal: Optional[str] = None,
        planner: str = "",
        min_confidence: Optional[float] = None,
    ) -> dict[str, Any]:
        """Grounds or parses, plans and executes; the report of `strata run --json`."""
    def state(self) -> dict[str, Any]:
        """{'agent': {'x', 'y', 'facing'}, 'blocks': [{'name', 'x', 'y'}], 'text'}."""
    def reset(self) -> None:
        """Puts the body back at the world's start state."""
    def step(self, action: str) -> dict[str, Any]:
        """Executes one primitive; {'ok', 'failure', 'state'}."""
    def trajectory(self) -> list[tuple[float, float, float]]:
        """The body's poses so far, (x_m, y_m, yaw_rad), oldest first."""
    def map(self) -> dict[str, Any]:
        """The map's name, width, height, cell_size_m and rooms."""

def eval(
    grounder: str,
    *,
    corpus: str = "",
    protocol: str = "paper",
    trials: int = 3,
    folds: int = 10,
    seed: int = 1,
    threads: int = 0,
    params: dict[str, Any] = ...,
) -> dict[str, Any]:
    """Evaluates a grounder plugin; the object `strata eval --json` prints."""
