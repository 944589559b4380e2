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
                     f"{r.min_separation:.1f} m, off the water {r.off_water}")
    m = t.boats.mean(numeric_only=True)
    lines.append(f"means per boat: |lat acc| {m.lat_accel_area:.2f} m/s, |yaw rate| "
                 f"{m.yaw_rate_area:.3f} rad, |lat jerk| {m.lat_jerk_area:.2f} m/s^2; Frechet "
                 f"N-O {m.objective_unfairness:.1f} m, N-S {m.subjective_unfairness:.1f} m, S-O "
                 f"{m.subjectivity_gap:.1f} m")
    s, hits = t.scenario, " / ".join(str(h) for h in t.runs.obstacle_hits)
    lines.append(f"scenario {s['name']} ({s['title']}, rules {s['rules']}): {len(s['fleets'])} "
                 f"fleet{'' if len(s['fleets']) == 1 else 's'}, obstacle hits {hits}")
    parts = []
    for e in t.encounters.itertuples():
        kind = e.Index
        part = f" {kind} {e.pairs}"
        if e.pairs > 0:
            part += f" (collisions {e.collisions}, min separation {e.min_separation:.1f} m"
            if kind in ("crossing", "overtaking"):  # a stand-on vessel
                part += f", right of way to the COLREGs stand-on vessel {e.culture_agrees}"
            part += ")"
        parts.append(part)
    lines.append("encounters (nominal):" + ";".join(parts))
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("scenario", [None, "crossing"])
def test_a_trial_is_culture_sim(cli, examples, boat, tmp_path, scenario):
    t = culture.sim(boat, seed=3, trial=1, strategy="min_cost", budget=25, scenario=scenario)
    done = cli("sim", examples / "boat.culture", "--seed", 3, "--trial", 1, "--strategy",
               "min_cost", "--budget", 25, "--svg", tmp_path / "t.svg", "--html",
               tmp_path / "t.html", "--trajectories", tmp_path / "t.csv",
               *(["--scenario", scenario] if scenario else []))
    assert printed(t) == done.stdout
    # --trajectories' rows are the DataFrame's, rounded as the file rounds them
    traj = t.trajectories
    rows = [f"min_cost,1,{r.run},{r.boat},{r.fleet},{r.t:.2f},{r.x:.2f},{r.y:.2f},"
            f"{r.heading:.4f},{r.speed:.2f}" for r in traj.itertuples()]
    assert rows == (tmp_path / "t.csv").read_text().splitlines()[1:]
    assert t.svg() == (tmp_path / "t.svg").read_text()
    assert t.html() == (tmp_path / "t.html").read_text()
    assert len(t.pairs) == t.dialogues
    assert t.pairs.conceded.sum() == t.conceded
    assert (t.pairs.winner != t.pairs.omega_winner).sum() == t.unfair_winner


def test_trajectories_are_the_runs(boat):
    t = culture.sim(boat, budget=10, step_limit=6000)
    traj = t.trajectories
    assert list(traj.columns) == ["run", "boat", "fleet", "t", "x", "y", "heading", "speed"]
    assert list(traj.fleet.cat.categories) == t.scenario["fleets"]
    assert traj.attrs["units"]["speed"] == "m/s"
    assert list(traj.run.cat.categories) == ["nominal", "subjective", "objective"]
    for run, r in t.runs.iterrows():
        ends = traj[traj.run == run].groupby("boat").t.max()
        # every boat ends when it arrived, else at the run's last step
        assert ends.max() == pytest.approx(r.seconds)
        assert (ends <= r.seconds + 1e-9).all()
    p = t.path("objective", 5)
    assert p.shape[1] == 5 and p[0, 0] == t.boats.depart[5]
    mine = traj[(traj.run == "objective") & (traj.boat == 5)][["t", "x", "y", "heading", "speed"]]
    assert (mine.to_numpy() == p).all()
    s = t.series("nominal", 5)
    assert len(s) > 0 and s.attrs["units"]["lat_accel"] == "m/s^2"
    assert len(t.agents) == len(t.boats) == 16


@pytest.mark.parametrize("scenario", [None, "crossing"])
def test_the_boat_study_is_culture_sim_trials(cli, examples, boat, tmp_path, scenario):
    calls = []
    r = culture.sim(boat, out=tmp_path / "py", threads=2, scenario=scenario,
                    progress=lambda done, total: calls.append((done, total)), **STUDY)
    assert r.kind == "sim" and calls[0] == (0, 8) and calls[-1] == (8, 8)
    cli("sim", examples / "boat.culture", "--out", tmp_path / "cli", *STUDY_ARGS,
        *(["--scenario", scenario] if scenario else []))
    assert r.digest == cli("export-results", tmp_path / "cli", "--digest").stdout.strip()
    assert r.fact("scenario") == f"{scenario or 'parade'}.toml"
    assert r.fact("scenario_name") == (scenario or "parade")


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


def test_a_scenario_file_with_an_error_is_refused_at_its_line(boat, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "bad"\ntitle = "bad"\nwobble = 3\n')
    with pytest.raises(ValueError, match=r"bad.toml:3:1: error: .*wobble"):
        culture.sim(boat, scenario=bad)
    with pytest.raises(ValueError, match="scenario 'nowhere': no such file, nor a shipped "
                                         "scenario \\(known: crossing, intersection"):
        culture.sim(boat, scenario="nowhere")
    # The one rule of the CLI (sim::resolve_scenario): a near name is suggested.
    with pytest.raises(ValueError, match="did you mean `crossing`"):
        culture.sim(boat, scenario="crosing")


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
