# Type stubs of the compiled extension culture._culture (python/src/*.cpp). The package's own
# additions (Culture.warnings, nodes, table, to_networkx) are declared here too, as the classes
# carry them once `import culture` has run.
from os import PathLike
from typing import Any, Callable, Literal, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

Role = Literal["pro", "opp"]
AgentLike = Union["Agent", str, dict[str, Union[int, bool, str]]]
BudgetLike = Union[None, int, float, str]
Budget = Union[BudgetLike, tuple[BudgetLike, BudgetLike]]

class Feature:
    name: str
    kind: Literal["int", "bool", "enum"]
    values: list[str]
    min: int
    max: int
    cost: int
    default: Optional[int]
    label: str
    unit: str

class Argument:
    name: str
    sentence: str
    motion: bool
    hypothesis_cost: int
    fact_cost: int
    hypothesis_discloses: list[int]
    fact_discloses: list[int]

class Agent:
    """An agent of a culture: a name and one value per feature."""
    name: str
    display_name: str
    budget: Optional[int]
    values: dict[str, Union[int, bool, str]]
    array: npt.NDArray[np.int32]
    def __getitem__(self, feature: str) -> Union[int, bool, str]: ...

class Dialogue:
    """A dialogue played to its end by Culture.play()."""
    winner: Role
    end: Literal["convinced", "conceded"]
    omega: Role
    objective_loss: int
    subjectively_unfair: bool
    spent: tuple[int, int]
    budgets: tuple[Optional[int], Optional[int]]
    strategies: tuple[str, str]
    pro: Agent
    opp: Agent
    nodes: npt.NDArray[np.uint32]
    moves: list[dict[str, Any]]
    disclosures: dict[str, dict[str, Union[int, bool, str]]]
    unaffordable: list[str]
    explanation: str
    def to_dict(self) -> dict[str, Any]: ...

class Culture:
    """A compiled culture: made by culture.compile()."""
    name: str
    description: str
    source_path: str
    accounting: Literal["per_argument", "per_feature"]
    default_budget: Optional[int]
    features: list[Feature]
    arguments: list[Argument]
    attacks: npt.NDArray[np.uint32]
    node_names: list[str]
    node_attacks: npt.NDArray[np.uint32]
    agents: list[Agent]
    # Added by the package (culture/__init__.py):
    warnings: tuple[Any, ...]
    nodes: np.recarray
    def table(self, agents: Optional[Sequence[AgentLike]] = None,
              motion: Optional[str] = None) -> Any: ...
    def to_networkx(self) -> Any: ...
    def export(self, format: Literal["i23", "apx", "dot", "json", "af"]) -> str: ...
    def agent(self, spec: AgentLike, name: Optional[str] = None) -> Agent: ...
    def draw_agents(self, n: int, seed: int = 1, trial: int = 0) -> list[Agent]: ...
    def agent_array(self, agents: Sequence[AgentLike]) -> npt.NDArray[np.int32]: ...
    def omega(self, pro: AgentLike, opp: AgentLike, motion: Optional[str] = None) -> Role: ...
    def play(self, pro: AgentLike, opp: AgentLike,
             strategy: Union[str, tuple[str, str]] = "defensive", budget: Budget = None,
             seed: int = 1, motion: Optional[str] = None) -> Dialogue:
        """Plays one dialogue between two agents, as `culture play` does."""
    def play_many(self, pros: Union[Sequence[AgentLike], npt.ArrayLike],
                  opps: Union[Sequence[AgentLike], npt.ArrayLike],
                  strategy: Union[str, tuple[str, str]] = "defensive", budget: Any = None,
                  seed: Union[int, npt.ArrayLike] = 1, motion: Optional[str] = None,
                  omega: bool = True, threads: int = 1) -> dict[str, np.ndarray]:
        """Plays one dialogue per pair with the GIL released; a dict of NumPy arrays."""

def compile_file(path: Union[str, PathLike], include: Sequence[str],
                 stdlib: Optional[str]) -> tuple[Optional[Culture], list[dict[str, Any]]]: ...
def compile_text(text: str, name: str, include: Sequence[str],
                 stdlib: Optional[str]) -> tuple[Optional[Culture], list[dict[str, Any]]]: ...
def load_cbin(path: Union[str, PathLike]) -> tuple[Optional[Culture], list[dict[str, Any]]]: ...
def looks_compiled(path: Union[str, PathLike]) -> bool: ...
def solve(n_args: int, attacks: npt.ArrayLike, task: str, arg: Optional[int] = None,
          limit: Optional[int] = None) -> Any: ...
def tasks() -> list[str]: ...
def strategies() -> list[str]: ...
def strategy_description(name: str) -> str: ...
def random_culture(seed: int, arguments: int = 50, attacks: int = 400,
                   convention: Literal["authors", "paper"] = "authors") -> Culture: ...

class StoreError(OSError): ...

class Store:
    kind: str
    path: str
    params: dict[str, str]
    tables: list[str]
    def schema(self, table: str) -> list[dict[str, Any]]: ...
    def columns(self, table: str) -> list[npt.NDArray[np.int64]]: ...
    def fact(self, key: str) -> Optional[str]: ...
    def done_units(self) -> list[int]: ...
    def digest(self) -> str: ...

def open_results(path: Union[str, PathLike]) -> Store: ...
def run_study(kind: str, culture: Optional[Culture], options: dict[str, Any],
              progress: Optional[Callable[[int, int], None]] = None) -> tuple[int, int]: ...

RunName = Literal["nominal", "subjective", "objective"]

class SimTrial:
    """One simulated trial (culture.sim wraps it in culture.SimTrial)."""
    strategy: str
    budget: int
    seed: int
    trial: int
    boat_count: int
    hz: float
    step_limit: int
    dialogues: int
    conceded: int
    unfair_winner: int
    model: str
    boats: list[Agent]
    def runs(self) -> dict[str, Any]: ...
    def encounters(self) -> dict[str, Any]: ...
    def scenario(self) -> dict[str, Any]: ...
    def boat_metrics(self) -> dict[str, Any]: ...
    def pairs(self) -> dict[str, Any]: ...
    def path(self, run: RunName, boat: int) -> npt.NDArray[np.float64]: ...
    def series(self, run: RunName, boat: int) -> dict[str, Any]: ...
    def trajectories(self) -> dict[str, Any]: ...
    def svg(self) -> str: ...
    def html(self) -> str: ...

def sim_trial(culture: Culture, seed: int, trial: int, strategy: str, budget: Optional[int],
              step_limit: Optional[int], scenario: Union[str, PathLike]) -> SimTrial: ...
def resolve_scenario(scenario: Optional[str], folder: str) -> str: ...
def run_sim_study(culture: Culture, options: dict[str, Any],
                  progress: Optional[Callable[[int, int], None]] = None) -> int: ...
