"""The culture toolchain from Python: compile cultures, play privacy-aware dialogues, solve
argumentation frameworks, run the fairness studies and the boat simulator, and read their
results.

    import culture
    c = culture.compile("examples/seat.culture")
    d = c.play("belle", "cadence", strategy="defensive", budget=10)
    print(d.explanation)            # the text `culture play` prints
    d.winner, d.end, d.omega        # "pro", "conceded", "opp"

The engine is the one the `culture` command runs (the compiled extension culture._culture):
the same cultures, dialogues, solver answers and study results.
"""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path
from typing import Iterable, Optional, Sequence, Union

from . import _culture
from ._culture import (Agent, Argument, Culture, Dialogue, Feature, StoreError,
                       random_culture)
from ._results import Results
from ._solve import Decision, from_networkx, solve, tasks, to_networkx
from ._sim import SimTrial, sim
from ._study import study

__version__ = _culture.__version__

__all__ = [
    "Agent", "Argument", "CompileError", "Culture", "Decision", "Diagnostic", "Dialogue",
    "Results", "SimTrial", "StoreError",
    "Feature", "compile", "from_networkx", "random_culture", "sim", "solve", "strategies", "study",
    "tasks", "to_networkx",
]


@dataclasses.dataclass(frozen=True)
class Note:
    """A place related to a diagnostic ("first declared here")."""
    message: str
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]


@dataclasses.dataclass(frozen=True)
class Diagnostic:
    """One compiler diagnostic: `culture check` prints it as
    ``file:line:column: severity[code]: message`` followed by the source line and the notes."""
    severity: str  # "error" or "warning"
    code: Optional[str]  # "E021"; None for a .cbin that cannot be loaded
    message: str
    file: Optional[str]
    line: Optional[int]  # 1-based; None for a problem with no place (a file not read)
    column: Optional[int]  # 1-based, in bytes
    notes: tuple[Note, ...]
    rendered: str  # the text `culture check` prints for it

    def __str__(self) -> str:
        return self.rendered


class CompileError(Exception):
    """The culture did not compile. ``diagnostics`` holds every diagnostic the compiler found
    (errors and warnings, in the order found); ``errors`` only the errors; str() is the text
    `culture check` prints."""

    def __init__(self, diagnostics: Sequence[Diagnostic]):
        self.diagnostics = tuple(diagnostics)
        self.errors = tuple(d for d in self.diagnostics if d.severity == "error")
        first = self.errors[0] if self.errors else None
        summary = f"{len(self.errors)} error(s)"
        if first is not None:
            where = f"{first.file}:{first.line}:{first.column}: " if first.line else ""
            summary += f"; first: {where}{first.code or 'error'}: {first.message}"
        super().__init__(summary)

    def __str__(self) -> str:
        return "".join(d.rendered for d in self.diagnostics) or super().__str__()


def _diagnostic(raw: dict) -> Diagnostic:
    notes = tuple(Note(n["message"], n["file"], n["line"], n["column"]) for n in raw["notes"])
    return Diagnostic(raw["severity"], raw["code"], raw["message"], raw["file"], raw["line"],
                      raw["column"], notes, raw["rendered"])


def _packaged(name: str) -> Optional[str]:
    """A data folder beside the package ("stdlib", "scenarios"): installed with it (pip
    install), or the build tree's share/culture/NAME (build/python/culture -> build/share/culture),
    found as the driver finds it beside its executable (runtime/base resources.h). None when
    neither exists."""
    package = Path(__file__).resolve().parent
    if (package / name).is_dir():
        return str(package / name)
    for folder in list(package.parents)[:4]:
        candidate = folder / "share" / "culture" / name
        if candidate.is_dir():
            return str(candidate.resolve())
    return None


def _packaged_stdlib() -> Optional[str]:
    """The stdlib beside the package (_packaged)."""
    return _packaged("stdlib")


def _is_path(source: Union[str, os.PathLike]) -> bool:
    if isinstance(source, os.PathLike):
        return True
    return "\n" not in source and source.strip().endswith((".culture", ".cbin"))


def compile(source: Union[str, os.PathLike], include: Iterable[Union[str, os.PathLike]] = (),
            name: str = "<text>") -> Culture:
    """Compiles a culture and returns it.

    source: a path (a str ending in .culture or .cbin, or a pathlib.Path) or the culture's text.
        A .cbin (`culture build`'s output) is loaded.
    include: folders searched for `import a.b` before $CULTURE_PATH and the stdlib, as
        `culture -I DIR`.
    name: how diagnostics name the file when compiling text.

    Raises CompileError carrying every diagnostic when there are errors. Warnings are not
    printed: they are the returned culture's ``warnings``.
    """
    folders = [str(Path(f)) for f in include]
    stdlib = _packaged_stdlib()
    if _is_path(source):
        path = Path(source)
        if _culture.looks_compiled(str(path)):
            result, raw = _culture.load_cbin(str(path))
        else:
            result, raw = _culture.compile_file(str(path), folders, stdlib)
    else:
        result, raw = _culture.compile_text(str(source), name, folders, stdlib)
    diagnostics = [_diagnostic(d) for d in raw]
    if result is None:
        raise CompileError(diagnostics)
    result._warnings = tuple(d for d in diagnostics if d.severity == "warning")
    return result


def strategies() -> list[str]:
    """The strategy names play() takes, built-ins first."""
    return _culture.strategies()


def _culture_warnings(self: Culture) -> tuple[Diagnostic, ...]:
    """The compiler's warnings for this culture (empty for a loaded .cbin)."""
    return getattr(self, "_warnings", ())


def _nodes(self: Culture):
    """The expansion's nodes as a NumPy structured array in canonical order (node id = row, as
    `culture dump --af` numbers them): fields ``argument`` (base argument id), ``fact`` (bool:
    a fact, else a hypothesis), ``role`` (0 pro, 1 opp) and ``cost`` (what uttering it first
    costs, as dumps show)."""
    import numpy
    argument, fact, role, cost = self._node_columns()
    return numpy.rec.fromarrays([argument, fact, role, cost],
                                names=["argument", "fact", "role", "cost"])


def _table(self: Culture, agents: Optional[Sequence] = None, motion: Optional[str] = None):
    """omega for every ordered pair of agents (default: the sample agents): a pandas DataFrame
    (rows: the proponent, columns: the opponent; "pro" / "opp", None on the diagonal), or a list
    of lists without pandas."""
    agents = list(self.agents if agents is None else agents)
    objects = [self.agent(a) if not isinstance(a, Agent) else a for a in agents]
    matrix = self._omega_matrix(objects, motion)
    names = [a.name for a in objects]
    cells = [[None if v < 0 else ("pro" if v == 0 else "opp") for v in row] for row in matrix]
    try:
        import pandas
    except ImportError:
        return cells
    frame = pandas.DataFrame(cells, index=names, columns=names)
    frame.index.name, frame.columns.name = "pro", "opp"
    return frame


def _to_networkx(self: Culture):
    """The expansion as a networkx.DiGraph (nodes: ids with ``name``, ``argument``, ``fact``,
    ``role`` and ``cost`` attributes; edges: attacks)."""
    return to_networkx(self)


Culture.warnings = property(_culture_warnings)
Culture.nodes = property(_nodes)
Culture.table = _table
Culture.to_networkx = _to_networkx
