"""culture.study: the fairness studies of `culture study`, run from Python on the same engine."""

from __future__ import annotations

import os
from typing import Callable, Optional, Union

from . import _culture
from ._results import Results

Progress = Union[None, bool, Callable[[int, int], None]]


def study(kind: str, culture: Union[None, _culture.Culture, str, os.PathLike] = None, *,
          out: Union[str, os.PathLike], progress: Progress = None, **options) -> Results:
    """Runs a study as `culture study KIND` does and returns its Results.

    kind: "random" (the paper's randomised experiment), "culture" (an audit of `culture`) or
        "tournament" (every strategy against every strategy on `culture`).
    culture: a compiled Culture, or what culture.compile takes (a path, or a culture's text).
    out: the output folder (its results.sqlite is the store).
    options: as the command's options, dashes as underscores: seed, trials (random: 1900 by
        default, else 1), agents, budgets ("0..59"), strategies (a list), threads (0: all
        cores), shard ("k/N"), resume, unrestricted, convention, arguments, attacks, y1, y2,
        budget, budget_pro, budget_opp. Same options, same results (digest) as the command.
    progress: a callable progress(done, total), called at most ten times a second (and for the
        first and the last trial) with the trials this run has computed and those it computes
        (a resumed run counts only the trials left), or True for a tqdm bar (when tqdm is
        installed; nothing otherwise).

    Ctrl-C (KeyboardInterrupt) stops the study once the trials under way finish: those done are
    committed, and the same call with resume=True completes the store (the same digest as an
    uninterrupted run). What progress raises stops it the same way and is raised again.

    Raises ValueError for a bad option (naming it), culture.StoreError for a store problem.
    """
    if isinstance(culture, (str, os.PathLike)):
        from . import compile  # the package's, imported here: it imports this module
        culture = compile(culture)
    options["out"] = os.fspath(out)
    if "budgets" in options and not isinstance(options["budgets"], str):
        low, high = options["budgets"][0], options["budgets"][-1]  # (lo, hi) or a range
        options["budgets"] = f"{low}..{high}"
    for name in ("budget", "budget_pro", "budget_opp"):
        if name in options and options[name] is not None:
            options[name] = str(options[name])
    with _reporter(progress, "trial") as report:
        _culture.run_study(kind, culture, options, report)
    return Results(out)


class _reporter:
    """The progress(done, total) callback a run calls (about ten times a second at most): the
    user's callable, a tqdm bar (progress=True, when tqdm is installed) or None. A context
    manager: the bar is closed however the run ends (Ctrl-C included)."""

    def __init__(self, progress: Progress, unit: str):
        self._tqdm = self._bar = self._call = None
        self._unit = unit
        if progress is True:
            try:
                from tqdm.auto import tqdm
            except ImportError:
                return
            self._tqdm = tqdm
        elif callable(progress):
            self._call = progress
        elif progress not in (None, False):
            raise TypeError(f"progress: a callable(done, total), True or None, not {progress!r}")

    def __enter__(self):
        return self._advance if self._tqdm is not None else self._call

    def _advance(self, done: int, total: int) -> None:
        if self._bar is None:  # at the run's first call, which knows the total
            self._bar = self._tqdm(total=total, unit=self._unit)
        self._bar.update(done - self._bar.n)

    def __exit__(self, *exc) -> None:
        if self._bar is not None:
            self._bar.close()
