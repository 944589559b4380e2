"""culture.sim against `culture sim`: one trial (the lines it prints, its SVG and replay) and the
boat study (the same digest, stopped and resumed)."""

import pytest

import culture

STUDY = dict(trials=3, strategies=["min_cost", "defensive"], privacy_agents=40,
             privacy_dialogues=300, seed=2, budget=20)
STUDY_ARGS = ["--trials", 3, "--strategies", "min_cost,defensive", "--privacy-agents", 40,
              "--privacy-dialogues", 300, "--seed", 2, "--budget", 20, "--quiet"]


@pytest.fixture(scope="module")
def boat(examples):
    return culture.compile(examples / "boat.culture")


def printed(t):
    """The lines `culture sim` prints for a trial, from the SimTrial's tables."""
    n = len(t.boats)
    lines = [f"trial {t.trial} (seed {t.seed}): {n} boats, strategy {t.strategy}, budget "
             f"{t.budget} per boat (2g = {2 * t.budget})",
             f"dialogues {t.dialogues}, ended by concession {t.conceded}, winner differs from "
             f"omega {t.unfair_winner}"]
    for run, r in t.runs.iterrows():
        limit = " (STEP LIMIT REACHED)" if r.step_limit_reached else ""
        lines.append(f"{run:<10} {r.steps:>6} steps ({r.seconds:.0f} s), {r.arrived}/{n} "
                     f"arrived{limit}, collisions {r.collisions}, min separation "
                     f"{r.min_separation:.1f} m")
    m = t.boats.mean()
    lines.append(f"means per boat: |lat acc| {m.lat_accel_area:.2f} m/s, |yaw rate| "
                 f"{m.yaw_rate_area:.3f} rad, |lat jerk| {m.lat_jerk_area:.2f} m/s^2; Frechet "
                 f"N-O {m.objective_unfairness:.1f} m, N-S {m.subjective_unfairness:.1f} m, S-O "
                 f"{m.subjectivity_gap:.1f} m")
    return "\n".join(lines) + "\n"


def test_a_trial_is_culture_sim(cli, examples, boat, tmp_path):
    t = culture.sim(boat, seed=3, trial=1, strategy="min_cost", budget=25)
    done = cli("sim", examples / "boat.culture", "--seed", 3, "--trial", 1, "--strategy",
               "min_cost", "--budget", 25, "--svg", tmp_path / "t.svg", "--html",
               tmp_path / "t.html")
    # The scenario and encounter lines of `culture sim` (sim-scen's scenarios) are not in the
    # binding yet: every other line is the same.
    assert printed(t) == "".join(line for line in done.stdout.splitlines(True)
                                 if not line.startswith(("scenario ", "encounters ")))
    assert t.svg() == (tmp_path / "t.svg").read_text()
    assert t.html() == (tmp_path / "t.html").read_text()
    assert len(t.pairs) == t.dialogues
    assert t.pairs.conceded.sum() == t.conceded
    assert (t.pairs.winner != t.pairs.omega_winner).sum() == t.unfair_winner


def test_trajectories_are_the_runs(boat):
    t = culture.sim(boat, budget=10, step_limit=6000)
    traj = t.trajectories
    assert list(traj.columns) == ["run", "boat", "t", "x", "y", "heading", "speed"]
    assert traj.attrs["units"]["speed"] == "m/s"
    assert list(traj.run.cat.categories) == ["nominal", "subjective", "objective"]
    for run, r in t.runs.iterrows():
        ends = traj[traj.run == run].groupby("boat").t.max()
        # every boat ends when it arrived, else at the run's last step
        assert ends.max() == pytest.approx(r.seconds)
        assert (ends <= r.seconds + 1e-9).all()
    p = t.path("objective", 5)
    assert p.shape[1] == 5 and p[0, 0] == 0.0
    mine = traj[(traj.run == "objective") & (traj.boat == 5)][["t", "x", "y", "heading", "speed"]]
    assert (mine.to_numpy() == p).all()
    s = t.series("nominal", 5)
    assert len(s) > 0 and s.attrs["units"]["lat_accel"] == "m/s^2"
    assert len(t.agents) == len(t.boats) == 16


def test_the_boat_study_is_culture_sim_trials(cli, examples, boat, tmp_path):
    calls = []
    r = culture.sim(boat, out=tmp_path / "py", threads=2,
                    progress=lambda done, total: calls.append((done, total)), **STUDY)
    assert r.kind == "sim" and calls[0] == (0, 8) and calls[-1] == (8, 8)
    cli("sim", examples / "boat.culture", "--out", tmp_path / "cli", *STUDY_ARGS)
    assert r.digest == cli("export-results", tmp_path / "cli", "--digest").stdout.strip()


class Stop(Exception):
    pass


def test_a_stopped_boat_study_resumes(cli, examples, boat, tmp_path):
    def stop(done, total):
        if done > 0:
            raise Stop
    with pytest.raises(Stop):
        culture.sim(boat, out=tmp_path / "s", threads=1, progress=stop, **STUDY)
    assert 1 <= len(culture.Results(tmp_path / "s").units_done) < 8
    r = culture.sim(boat, out=tmp_path / "s", resume=True, **STUDY)
    assert len(r.units_done) == 8
    cli("sim", examples / "boat.culture", "--out", tmp_path / "cli", *STUDY_ARGS)
    assert r.digest == cli("export-results", tmp_path / "cli", "--digest").stdout.strip()


def test_options_of_the_other_mode_are_refused(boat, tmp_path):
    with pytest.raises(ValueError, match="strategy= shows one trial"):
        culture.sim(boat, trials=1, strategy="random", out=tmp_path / "a")
    with pytest.raises(ValueError, match="out= is an option of the study"):
        culture.sim(boat, out=tmp_path / "b")
    with pytest.raises(ValueError, match="needs out="):
        culture.sim(boat, trials=1)
    with pytest.raises(ValueError, match="budget=0"):
        culture.sim(boat, budget=0)
    with pytest.raises(ValueError, match="step_limit"):
        culture.sim(boat, step_limit=10**9)
    with pytest.raises(ValueError, match="unknown strategy 'sneaky'"):
        culture.sim(boat, strategy="sneaky")
    with pytest.raises(ValueError, match="trials 0"):
        culture.sim(boat, trials=0, out=tmp_path / "c")
    with pytest.raises(ValueError, match="run 'fast'"):
        culture.sim(boat, step_limit=200).path("fast", 0)
