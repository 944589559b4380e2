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
