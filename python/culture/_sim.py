"""culture.sim: the boat simulator of `culture sim`, one trial or the boat study, from Python."""

from __future__ import annotations

import os
from typing import Optional, Sequence, Union, overload

from . import _culture
from ._results import Results
from ._study import Progress, _reporter

# The SI unit of each column of the trial's tables.
_UNITS = {
    "seconds": "s", "min_separation": "m", "start_x": "m", "start_y": "m", "goal_x": "m",
    "goal_y": "m", "lat_accel_area": "m/s", "yaw_rate_area": "rad", "lat_jerk_area": "m/s^2",
    "objective_unfairness": "m", "subjective_unfairness": "m", "subjectivity_gap": "m",
    "met_seconds": "s", "min_distance": "m", "t": "s", "x": "m", "y": "m", "heading": "rad",
    "speed": "m/s", "lat_accel": "m/s^2", "yaw_rate": "rad/s", "depart": "s",
}
Scenario = Union[None, str, os.PathLike]

_TRIAL_ONLY = ("trial", "strategy")

# What each keyword means is in sim()'s docstring.
_STUDY_ONLY = ("out", "strategies", "threads", "shard", "resume", "privacy_agents",
               "privacy_dialogues", "progress")


def _scenario_file(scenario: Scenario) -> str:
    """The file `culture sim --scenario ARG` reads (sim::resolve_scenario: a path, or the name of a
    scenario shipped beside the package or in the build tree's share/culture/scenarios); a
    pathlib.Path is always a path. None is the paper's parade."""
    from . import _packaged
    if isinstance(scenario, os.PathLike):
        return os.fspath(scenario)
    return _culture.resolve_scenario(scenario, _packaged("scenarios") or "")


def _frame(columns: dict, index: Optional[str] = None):
    import pandas
    frame = pandas.DataFrame(columns)
    frame.attrs["units"] = {c: _UNITS[c] for c in frame.columns if c in _UNITS}
    return frame.set_index(index) if index else frame


class SimTrial:
    """One simulated trial: the Nominal, Subjective and Objective runs of one scenario, the
    same as `culture sim FILE --seed SEED --trial TRIAL` (same numbers, same SVG and replay).

        t = culture.sim(c, seed=1, trial=0, strategy="defensive", budget=30, scenario="parade")
        t.scenario                   # name, title, rules, fleets, water, obstacles
        t.runs                       # DataFrame, one row per run: steps, seconds, arrived, ...
        t.encounters                 # DataFrame: the Nominal run's pairs by encounter type
        t.boats                      # DataFrame, one row per boat: the metrics of sections 6.5-6.6
        t.boats.mean(numeric_only=True)  # the "means per boat" line of `culture sim`
        t.pairs                      # DataFrame, the dialogues (pairs that met): who won, omega's
        t.trajectories               # DataFrame: run, boat, fleet, t, x, y, heading, speed (SI)
        t.path("nominal", 3)         # NumPy (n, 5): t, x, y, heading, speed of boat 3
        open("t.html", "w").write(t.html())   # the replay of `culture sim --html`

    Every DataFrame's ``attrs["units"]`` gives the SI unit of its columns.
    """

    def __init__(self, trial: _culture.SimTrial):
        self._trial = trial

    @property
    def seed(self) -> int:
        """The run seed (trial t's seed is derived from it by the one seeding rule)."""
        return self._trial.seed

    @property
    def trial(self) -> int:
        """Which trial of the seed this is."""
        return self._trial.trial

    @property
    def strategy(self) -> str:
        """Both boats' dialogue strategy."""
        return self._trial.strategy

    @property
    def budget(self) -> int:
        """The privacy budget g per boat."""
        return self._trial.budget

    @property
    def model(self) -> str:
        """The simulator model's identity ("boat-2/<hash>"), as a boat study records it."""
        return self._trial.model

    @property
    def hz(self) -> float:
        """The fixed step rate (steps per second)."""
        return self._trial.hz

    @property
    def step_limit(self) -> int:
        """The steps after which a run ends with boats still under way."""
        return self._trial.step_limit

    @property
    def dialogues(self) -> int:
        """Pairs that came within r_max in the Nominal run (one dialogue each)."""
        return self._trial.dialogues

    @property
    def conceded(self) -> int:
        """Of those, the dialogues ended by a concession (agree to disagree)."""
        return self._trial.conceded

    @property
    def unfair_winner(self) -> int:
        """Of those, the dialogues whose winner was not omega's."""
        return self._trial.unfair_winner

    @property
    def agents(self) -> list:
        """The boats as agents of the culture (boat i is agent i of the trial)."""
        return self._trial.boats

    @property
    def scenario(self) -> dict:
        """The scenario: name, title, description, rules ("paper" or "colregs"), fleets (their
        names; boats' `fleet` indexes them), water (x_min, y_min, x_max, y_max in m), obstacles
        (name, (n, 2) array of corners in m)."""
        return self._trial.scenario()

    @property
    def runs(self):
        """One row per run (nominal, subjective, objective): steps, seconds,
        step_limit_reached, arrived, collisions, min_separation (m; inf with one boat),
        obstacle_hits, off_water (boats whose path left the water)."""
        return _frame(self._trial.runs(), "run")

    @property
    def encounters(self):
        """The Nominal run's pairs that met, by encounter type (head-on, crossing, overtaking):
        pairs, collisions, min_separation (m), culture_agrees (crossing and overtaking: the
        dialogue gave right of way to the COLREGs stand-on vessel)."""
        return _frame(self._trial.encounters(), "encounter")

    def _fleets(self, codes):
        import pandas
        return pandas.Categorical.from_codes(codes, categories=self.scenario["fleets"])

    @property
    def boats(self):
        """One row per boat: fleet, start and goal (m), speed (m/s, its top speed), depart (s),
        and the metrics: lat_accel_area
        (m/s), yaw_rate_area (rad), lat_jerk_area (m/s^2) of the Nominal run's middle 80%;
        objective_unfairness = Frechet(N, O), subjective_unfairness = Frechet(N, S),
        subjectivity_gap = Frechet(S, O) (m); min_separation (m, Nominal run)."""
        columns = self._trial.boat_metrics()
        columns["fleet"] = self._fleets(columns["fleet"])
        return _frame(columns, "boat")

    @property
    def pairs(self):
        """One row per pair of boats that met in the Nominal run (a < b): winner and
        omega_winner (boat ids), conceded, spent_share (z / 2g), met_seconds (when they came
        within r_max), min_distance (m)."""
        return _frame(self._trial.pairs())

    @property
    def trajectories(self):
        """Every boat's path in every run, sampled at 2 Hz plus each boat's last position: run
        (a Categorical: nominal, subjective, objective), boat, fleet, t (s from the start of the
        run), x, y (m, x east, y north), heading (rad, counter-clockwise from east), speed
        (m/s). The rows of `culture sim --trajectories`, at full precision."""
        import pandas
        columns = self._trial.trajectories()
        names = columns.pop("runs")
        columns["run"] = pandas.Categorical.from_codes(columns["run"], categories=names)
        columns["fleet"] = self._fleets(columns["fleet"])
        return _frame(columns)

    def path(self, run: str, boat: int):
        """One boat's path in one run as a NumPy (n, 5) array: t (s), x (m), y (m), heading
        (rad), speed (m/s). run: "nominal", "subjective" or "objective"."""
        return self._trial.path(run, boat)

    def series(self, run: str, boat: int):
        """One boat's per-step lateral acceleration (m/s^2) and yaw rate (rad/s) while under
        way in one run, as a DataFrame indexed by t (s)."""
        return _frame(self._trial.series(run, boat), "t")

    def svg(self) -> str:
        """The trajectories as SVG: the file `culture sim --svg` writes."""
        return self._trial.svg()

    def html(self) -> str:
        """The self-contained HTML replay, every dialogue explained: the file `culture sim
        --html` writes."""
        return self._trial.html()

    def __repr__(self) -> str:
        return (f"<SimTrial seed {self.seed} trial {self.trial}: {self._trial.boat_count} "
                f"boats, {self.strategy}, g = {self.budget}, {self.dialogues} dialogues>")


@overload
def sim(culture: _culture.Culture, *, seed: int = ..., budget: Optional[int] = ...,
        step_limit: Optional[int] = ..., scenario: Scenario = ..., trial: Optional[int] = ...,
        strategy: Optional[str] = ..., trials: None = ...) -> SimTrial: ...


@overload
def sim(culture: _culture.Culture, *, seed: int = ..., budget: Optional[int] = ...,
        step_limit: Optional[int] = ..., scenario: Scenario = ..., trials: int,
        out: Union[str, os.PathLike],
        strategies: Optional[Sequence[str]] = ..., threads: int = ...,
        shard: Optional[str] = ..., resume: bool = ..., privacy_agents: Optional[int] = ...,
        privacy_dialogues: Optional[int] = ..., progress: Progress = ...) -> Results: ...


def sim(culture: _culture.Culture, *, seed: int = 1, budget: Optional[int] = None,
        step_limit: Optional[int] = None, scenario: Scenario = None, trial: Optional[int] = None,
        strategy: Optional[str] = None, trials: Optional[int] = None,
        out: Union[str, os.PathLike, None] = None, strategies: Optional[Sequence[str]] = None,
        threads: int = 0, shard: Optional[str] = None, resume: bool = False,
        privacy_agents: Optional[int] = None, privacy_dialogues: Optional[int] = None,
        progress: Progress = None) -> Union[SimTrial, Results]:
    """The speedboat simulator, as `culture sim` runs it: speedboats negotiating right of way
    with the culture's dialogues (the boats argue its first motion, drawn from its population).

    Without trials: one trial, as `culture sim FILE`; returns a SimTrial (its runs, metrics,
    dialogues and trajectories as DataFrames and NumPy arrays, its SVG and replay).
        trial: which trial of the seed (default 0); strategy: both boats' dialogue strategy
        (default "defensive").

    With trials=N: the boat study, as `culture sim FILE --trials N --out DIR`, on the same study
    runner (store, threads, shards, resume: the same digest); returns its Results.
        out: the results folder (required); strategies: a list (default random, min_cost,
        offensive, defensive); threads (0: all cores); shard ("k/N"); resume;
        privacy_agents (default 1600) and privacy_dialogues (default 48000; 0: none): the
        privacy-efficiency experiment; progress: a callable progress(done, total) called at
        most ten times a second with the units this run computed and those it computes, or
        True for a tqdm bar (when tqdm is installed). Ctrl-C (KeyboardInterrupt) stops the
        study once the units under way finish, their rows committed: resume=True completes
        the store.

    Both: seed (default 1); budget: the privacy budget g per boat, 1..10^9 (default: the
    culture's `budget`); step_limit: steps (20 Hz) after which a run ends with boats still
    under way (default 24000); scenario: the water and the vessels, as `--scenario`: a
    scenario file (TOML, sim/README.md "Scenario files"; an error names its line) or a shipped
    scenario's name: "parade" (the paper's, default), "crossing", "overtaking",
    "intersection", "open_water".

    Options of the other mode are refused (ValueError), as the command refuses them; so are
    bad values, naming the option.
    """
    given = {name: value for name, value in locals().items()
             if name not in ("culture", "seed", "budget", "step_limit", "scenario", "trials")
             and value not in (None, False, 0)}
    if trials is None:
        for name in _STUDY_ONLY:
            if name in given:
                raise ValueError(f"{name}= is an option of the study: give trials=N")
        t = _culture.sim_trial(culture, seed, 0 if trial is None else trial,
                               "defensive" if strategy is None else strategy, budget, step_limit,
                               _scenario_file(scenario))
        return SimTrial(t)
    for name in _TRIAL_ONLY:
        if name in given:
            raise ValueError(f"{name}= shows one trial; leave out trials=")
    if out is None:
        raise ValueError("trials= needs out= (the results folder)")
    options = {"out": os.fspath(out), "seed": seed, "trials": trials, "budget": budget,
               "step_limit": step_limit, "strategies": list(strategies) if strategies else None,
               "privacy_agents": privacy_agents, "privacy_dialogues": privacy_dialogues,
               "threads": threads, "shard": shard, "resume": resume,
               "scenario": _scenario_file(scenario)}
    with _reporter(progress, "unit") as report:
        _culture.run_sim_study(culture, options, report)
    return Results(out)
