"""The module against the `culture` driver on the same cultures: the same dialogues (outcome,
moves, explanation text), the same solver answers and the same exports."""

import json

import pytest

import culture

STRATEGIES = ["defensive", "random", "cornering", "assured"]


@pytest.mark.parametrize("example", ["seat", "boat", "icu_triage", "four_way_stop"])
def test_dialogues_match_culture_play(cli, examples, example):
    path = examples / f"{example}.culture"
    c = culture.compile(path)
    names = [a.name for a in c.agents]
    pairs = [(p, o) for p in names for o in names if p != o][:6]
    for k, (pro, opp) in enumerate(pairs):
        strategy = STRATEGIES[k % len(STRATEGIES)]
        budget = [0, 3, 8, "unlimited"][k % 4]
        args = [path, "--pro", pro, "--opp", opp, "--strategy", strategy, "--budget", budget,
                "--seed", 5 + k]
        expected = json.loads(cli("play", *args, "--json").stdout)
        d = c.play(pro, opp, strategy=strategy, budget=budget, seed=5 + k)
        assert d.to_dict() == expected
        assert (d.winner, d.end, d.omega) == (expected["winner"], expected["end"],
                                              expected["objective"])
        assert [m["name"] for m in d.moves] == [m["arg"] for m in expected["moves"]]
        assert d.explanation == cli("play", *args).stdout


def test_drawn_agents_match_culture_play_seed(cli, examples):
    path = examples / "seat.culture"
    c = culture.compile(path)
    pro, opp = c.draw_agents(2, seed=9)
    expected = json.loads(cli("play", path, "--seed", 9, "--json").stdout)
    d = c.play(pro, opp, seed=9)
    assert (d.winner, d.end) == (expected["winner"], expected["end"])
    assert [m["name"] for m in d.moves] == [m["arg"] for m in expected["moves"]]


@pytest.mark.parametrize("example", ["seat", "boat"])
def test_exports_match_culture_export(cli, examples, example, tmp_path):
    path = examples / f"{example}.culture"
    c = culture.compile(path)
    for fmt in ("i23", "apx", "json"):
        assert c.export(fmt) == cli("export", path, "--format", fmt).stdout


def test_solver_answers_match_culture_solve(cli, examples, tmp_path):
    c = culture.compile(examples / "boat.culture")
    af = tmp_path / "boat.i23"
    af.write_text(c.export("i23"))
    n, attacks = len(c.node_names), c.node_attacks
    for task in ("DC-CO", "DS-PR", "DC-ST", "DS-ST", "DC-GR"):
        for arg in range(0, n, max(1, n // 7)):
            out = cli("solve", "-p", task, "-f", af, "-a", arg + 1).stdout.split("\n")
            answer = culture.solve(n, attacks, task, arg=arg)
            assert out[0] == ("YES" if answer else "NO"), (task, arg)
            if answer.witness is not None:
                assert out[1] == "w " + " ".join(str(x + 1) for x in answer.witness)
    for task in ("SE-PR", "SE-GR", "SE-ST"):
        out = cli("solve", "-p", task, "-f", af).stdout.strip()
        answer = culture.solve(n, attacks, task)
        assert out == ("NO" if answer is None else
                       "w " + " ".join(str(x + 1) for x in answer)).strip(), task
