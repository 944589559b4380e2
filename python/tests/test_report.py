"""Results.report(): the derived tables of `culture report`, by the same code, for every kind."""

import os
import subprocess

import pytest

import culture


def stores(examples, tmp_path):
    seat = culture.compile(examples / "seat.culture")
    boat = culture.compile(examples / "boat.culture")
    small = dict(trials=2, agents=6)
    yield "random", culture.study("random", out=tmp_path / "random", budgets="0..4", **small)
    yield "culture", culture.study("culture", seat, out=tmp_path / "culture", budgets="0..4",
                                   **small)
    yield "tournament", culture.study("tournament", seat, out=tmp_path / "tournament", **small)
    yield "sim", culture.sim(boat, out=tmp_path / "sim", trials=1, budget=20,
                             strategies=["min_cost", "defensive"], privacy_agents=40,
                             privacy_dialogues=200)


@pytest.mark.slow  # four `culture report` runs drawing their figures
def test_report_tables_are_culture_report(cli, examples, tmp_path):
    pandas = pytest.importorskip("pandas")
    expected_tables = {"random": {"curves", "privacy"}, "culture": {"curves", "privacy", "audit"},
                       "tournament": {"matrix"},
                       "sim": {"boat_metrics", "summary", "paired_tests", "trials", "step_limit",
                               "compare_path", "compare_meta", "water", "privacy", "study",
                               "encounters"}}
    made = dict(stores(examples, tmp_path))
    # The four reports at once: each is mostly matplotlib drawing its figures.
    reports = {kind: subprocess.Popen([os.environ["CULTURE_BIN"], "report", tmp_path / kind,
                                       "--out", tmp_path / f"{kind}-report"],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
               for kind in made}
    for kind, report in reports.items():
        assert report.wait() == 0, report.stderr.read()
    for kind, results in made.items():
        folder = tmp_path / f"{kind}-report"
        files = {p.stem: p for p in (folder / "data").glob("*.csv")}
        texts = results.report_csv()
        assert set(texts) == set(files) == expected_tables[kind], kind
        frames = results.report()
        for name, path in files.items():
            assert texts[name] == path.read_text(), (kind, name)
            pandas.testing.assert_frame_equal(
                frames[name], pandas.read_csv(path, keep_default_na=False, na_values=[""]))
        assert len(frames["privacy" if kind != "tournament" else "matrix"]) > 0


def test_an_empty_store_has_no_report_tables(tmp_path):
    def stop(done, total):
        raise KeyboardInterrupt
    with pytest.raises(KeyboardInterrupt):
        culture.study("random", out=tmp_path / "s", trials=2, agents=4, progress=stop)
    r = culture.Results(tmp_path / "s")
    assert r.units_done == [] and r.report() == {}
