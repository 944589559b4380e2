"""culture.study: the fairness studies of `culture study`, run from Python on the same engine."""

from __future__ import annotations

import os
import threading
from typing import Callable, Optional, Union

from . import _culture
from ._results import Results

Progress = Union[None, bool, Callable[[int, int], None]]


def study(kind: str, culture: Optional[_culture.Culture] = None, *, out: Union[str, os.PathLike],
          progress: Progress = None, **options) -> Results:
    """Runs a study as `culture study KIND` does and returns its Results.

    kind: "random" (the paper's randomised experiment), "culture" (an audit of `culture`) or
        "tournament" (every strategy against every strategy on `culture`).
    out: the output folder (its results.sqlite is the store).
    options: as the command's options, dashes as underscores: seed, trials (random: 1900 by
        default, else 1), agents, budgets ("0..59"), strategies (a list), threads (0: all
        cores), shard ("k/N"), resume, unrestricted, convention, arguments, attacks, y1, y2,
        budget, budget_pro, budget_opp. Same options, same results (digest) as the command.
    progress: a callable progress(done, total) called about twice a second with the trials
        committed, or True for a tqdm bar (when tqdm is installed).

    Raises ValueError for a bad option (naming it), culture.StoreError for a store problem.
    """
    options["out"] = os.fspath(out)
    if "budgets" in options and not isinstance(options["budgets"], str):
        low, high = options["budgets"][0], options["budgets"][-1]  # (lo, hi) or a range
        options["budgets"] = f"{low}..{high}"
    for name in ("budget", "budget_pro", "budget_opp"):
        if name in options and options[name] is not None:
            options[name] = str(options[name])
    report = _reporter(progress, _culture.study_trials(kind, dict(options)))
    if report is None:
        _culture.run_study(kind, culture, options)
        return Results(out)
    stop = threading.Event()
    watcher = threading.Thread(target=_watch, args=(out, report, stop), daemon=True)
    watcher.start()
    try:
        _culture.run_study(kind, culture, options)
    finally:
        stop.set()
        watcher.join()
    results = Results(out)
    report(len(results.units_done))
    return results


def _reporter(progress: Progress, total: int):
    """progress(done) for the study, or None without progress."""
    if progress is None or progress is False:
        return None
    if progress is True:
        try:
            from tqdm.auto import tqdm
        except ImportError:
            return None
        bar = tqdm(total=total, unit="trial")

        def advance(done: int) -> None:
            bar.update(done - bar.n)
            if done >= total:
                bar.close()
        return advance
    return lambda done: progress(done, total)


def _watch(out, report, stop: threading.Event) -> None:
    """Counts the committed units while the study runs (the store admits readers: WAL)."""
    import time
    last, pause = -1, 0.5
    while not stop.wait(pause):
        start = time.perf_counter()
        try:
            done = len(Results(out).units_done)
        except (OSError, RuntimeError):
            continue  # not created yet
        # Opening checks the store (quick_check): keep that a small share of the run.
        pause = max(0.5, 10 * (time.perf_counter() - start))
        if done != last:
            report(done)
            last = done
