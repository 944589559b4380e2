"""culture.study and culture.Results against `culture study` and `culture export-results`."""

import io

import pytest

import culture

SMALL = dict(trials=6, agents=8, budgets="0..6", seed=3)


def test_random_study_has_the_cli_digest(cli, tmp_path):
    seen = []
    r = culture.study("random", out=tmp_path / "py", threads=2,
                      progress=lambda done, total: seen.append((done, total)), **SMALL)
    cli("study", "random", "--out", tmp_path / "cli", "--trials", 6, "--agents", 8,
        "--budgets", "0..6", "--seed", 3, "--threads", 1, "--quiet")
    expected = cli("export-results", tmp_path / "cli", "--digest").stdout.strip()
    assert r.digest == expected
    assert r.kind == "random" and r.units_done == list(range(6))
    assert seen and seen[-1] == (6, 6)


def test_results_tables_are_export_results(cli, tmp_path):
    pandas = pytest.importorskip("pandas")
    r = culture.study("random", out=tmp_path / "s", **SMALL)
    assert r.tables
    for table in r.tables:
        frame = r[table]
        csv = cli("export-results", tmp_path / "s", "--csv", "-", "--table", table).stdout
        expected = pandas.read_csv(io.StringIO(csv))
        assert len(frame) == len(expected), table
        for header in expected.columns:
            name = header.split(" (")[0]
            unit = header[len(name) + 2:-1] if " (" in header else None
            assert name in frame.columns, (table, header)
            if unit:
                assert frame.attrs["units"][name] == unit
            mine = frame[name]
            theirs = expected[header]
            special = frame.attrs["special"].get(name)
            if special is not None:
                mine = mine.astype(object).where(mine != special[0], special[1])
            assert [str(x) for x in mine] == [str(x) for x in theirs], (table, name)


def test_culture_study_and_resume(cli, tmp_path, examples):
    c = culture.compile(examples / "seat.culture")
    out = tmp_path / "audit"
    first = culture.study("culture", c, out=out, trials=2, agents=6, budgets="0..4")
    again = culture.study("culture", c, out=out, trials=2, agents=6, budgets="0..4",
                          resume=True)
    assert again.digest == first.digest
    # A path is compiled as culture.compile would (it was a TypeError from pybind11).
    by_path = culture.study("culture", examples / "seat.culture", out=tmp_path / "by-path",
                            trials=2, agents=6, budgets="0..4")
    assert by_path.digest == first.digest
    cli("study", "culture", examples / "seat.culture", "--out", tmp_path / "cli", "--trials", 2,
        "--agents", 6, "--budgets", "0..4", "--quiet")
    assert first.digest == cli("export-results", tmp_path / "cli", "--digest").stdout.strip()


def test_bad_options_are_named(tmp_path, seat):
    with pytest.raises(ValueError, match="budgets"):
        culture.study("random", out=tmp_path / "a", budgets="5..2", trials=1)
    with pytest.raises(TypeError, match="unexpected option 'trails'"):
        culture.study("random", out=tmp_path / "b", trails=1)
    with pytest.raises(ValueError, match="needs culture"):
        culture.study("culture", out=tmp_path / "c")
    with pytest.raises(ValueError, match="kind"):
        culture.study("fancy", out=tmp_path / "d")
    with pytest.raises(culture.StoreError):
        culture.Results(tmp_path / "nothing-here")


class Stop(Exception):
    pass


def test_progress_comes_from_the_runner_at_a_bounded_rate(tmp_path):
    calls = []
    culture.study("random", out=tmp_path / "s", trials=30, agents=8, budgets="0..4", seed=2,
                  progress=lambda done, total: calls.append((done, total)))
    assert calls[0] == (0, 30) and calls[-1] == (30, 30)
    done = [d for d, _ in calls]
    assert done == sorted(done) and len(set(done)) == len(done)
    # resumed: only the trials left are counted
    calls.clear()
    culture.study("random", out=tmp_path / "s", trials=30, agents=8, budgets="0..4", seed=2,
                  resume=True, progress=lambda done, total: calls.append((done, total)))
    assert calls == [(0, 0)]


@pytest.mark.parametrize("how", ["callback", "ctrl-c"])
def test_an_interrupted_study_stops_cleanly_and_resumes(cli, tmp_path, how):
    """An exception raised by progress, or Ctrl-C (a real SIGINT while the study runs, with no
    callback: the runner's hook runs Python's signal handlers) stops the run between trials; the
    trials done are committed and resume=True completes the store to the uninterrupted digest."""
    import os
    import signal
    import threading
    import time
    trials = 200
    options = dict(trials=trials, agents=12, budgets="0..6", seed=4, threads=1)
    out = tmp_path / "s"

    def stop(done, total):
        if done > 0:
            raise Stop
    if how == "callback":
        with pytest.raises(Stop):
            culture.study("random", out=out, progress=stop, **options)
    else:
        def ctrl_c():
            # Not before a trial is committed. The hook always looks at the signals at its first
            # call (0 done) and then at most every 100 ms (python/src/progress.cpp): a signal
            # sent once the store merely exists could arrive before that first call, under load,
            # and stop the run with nothing done (the flake the old test admitted). A committed
            # trial is past that call, so the signal is seen at a later one, between trials,
            # with at least that trial kept. The first commit comes after 32 trials (or 500 ms:
            # runtime/study's kCommitUnits), with 168 more (a quarter of a second of CPU) to run;
            # the signal is seen within 100 ms, wall time: the run stopped at trial 36-55 of 200
            # (23-44 beside three busy processes, which slow the trials, not the 100 ms).
            while not (out / "results.sqlite").exists() or not culture.Results(out).units_done:
                time.sleep(0.002)
            os.kill(os.getpid(), signal.SIGINT)
        sender = threading.Thread(target=ctrl_c)
        sender.start()
        with pytest.raises(KeyboardInterrupt):
            culture.study("random", out=out, **options)
        sender.join()
    done = culture.Results(out).units_done
    assert 1 <= len(done) < trials and done == list(range(len(done)))
    r = culture.study("random", out=out, resume=True, **options)
    assert r.units_done == list(range(trials))
    cli("study", "random", "--out", tmp_path / "cli", "--trials", trials, "--agents", 12,
        "--budgets", "0..6", "--seed", 4, "--quiet")
    assert r.digest == cli("export-results", tmp_path / "cli", "--digest").stdout.strip()


def test_tqdm_bar_when_installed(tmp_path, capsys):
    pytest.importorskip("tqdm")
    culture.study("random", out=tmp_path / "s", trials=4, agents=6, budgets="0..3",
                  progress=True)
    assert "4/4" in capsys.readouterr().err
