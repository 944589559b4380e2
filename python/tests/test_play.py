"""Culture.play and Culture.play_many: dialogues, agents, budgets, strategies, batches."""

import math

import numpy
import pytest

import culture


def test_play_named_agents(seat):
    d = seat.play("belle", "cadence", strategy="defensive", budget=10)
    assert d.winner in ("pro", "opp") and d.end in ("convinced", "conceded")
    assert d.omega in ("pro", "opp")
    assert d.objective_loss == int(d.winner != d.omega)
    assert d.subjectively_unfair == (d.end == "conceded")
    names = [m["name"] for m in d.moves]
    assert names[0] == "Seat.H.pro"
    assert list(d.nodes) == [seat.node_names.index(n) for n in names]
    assert sum(m["cost"] for m in d.moves if m["player"] == "pro") == d.spent[0]
    assert sum(m["cost"] for m in d.moves if m["player"] == "opp") == d.spent[1]
    assert d.budgets == (10, 10) and d.strategies == ("defensive", "defensive")
    assert d.explanation.startswith("Belle (proponent, budget 10, defensive) vs Cadence")
    as_dict = d.to_dict()
    assert as_dict["winner"] == d.winner and as_dict["end"] == d.end
    assert [m["arg"] for m in as_dict["moves"]] == names


def test_disclosures_are_the_agents_values(seat):
    d = seat.play("belle", "cadence", budget="unlimited")
    belle, cadence = seat.agent("belle"), seat.agent("cadence")
    for feature, value in d.disclosures["pro"].items():
        assert belle[feature] == value
    for feature, value in d.disclosures["opp"].items():
        assert cadence[feature] == value
    assert d.budgets == (None, None)


def test_budget_forms(seat):
    unlimited = seat.play("belle", "cadence", budget=math.inf)
    assert unlimited.budgets == (None, None)
    assert seat.play("belle", "cadence", budget=(0, 5)).budgets == (0, 5)
    zero = seat.play("belle", "cadence", budget=0)
    assert zero.spent == (0, 0)
    with pytest.raises(ValueError, match="budget"):
        seat.play("belle", "cadence", budget=-1)
    with pytest.raises(TypeError):
        seat.play("belle", "cadence", budget=object())
    assert seat.play("belle", "cadence", budget=numpy.int64(4)).budgets == (4, 4)


def test_agents_from_dicts_specs_and_draws(seat):
    with pytest.raises(ValueError, match="missing value for health"):
        seat.agent({"age": 61})
    a = seat.agent({"age": 61, "health": "minor"}, name="old")
    assert a.name == "old" and a["age"] == 61
    changed = seat.agent("belle:age=61")
    assert changed["age"] == 61 and changed["health"] == seat.agent("belle")["health"]
    with pytest.raises(ValueError, match="age"):
        seat.agent({"age": 500})
    with pytest.raises(ValueError, match="no feature|unknown feature|features"):
        seat.agent({"height": 3})
    with pytest.raises(KeyError):
        a["height"]
    drawn = seat.draw_agents(5, seed=7)
    assert [x.name for x in drawn] == [f"agent{i}" for i in range(5)]
    assert [x.values for x in drawn] == [x.values for x in seat.draw_agents(5, seed=7)]
    d = seat.play({"age": 30, "health": "serious"}, drawn[0])
    assert d.pro.name == "pro" and d.pro["health"] == "serious"


def test_unknown_strategy_and_motion_are_value_errors(seat):
    with pytest.raises(ValueError, match="defensive"):
        seat.play("belle", "cadence", strategy="sneaky")
    with pytest.raises(ValueError, match="motion"):
        seat.play("belle", "cadence", motion="Older")


def test_strategy_pairs_and_every_strategy(seat):
    for name in culture.strategies():
        d = seat.play("belle", "cadence", strategy=(name, "min_cost"), budget=6, seed=3)
        assert d.strategies == (name, "min_cost")
        assert d.explanation  # the knowledge-based replay agrees with the fast path


def test_omega_and_table(seat):
    assert seat.omega("belle", "cadence") == seat.play("belle", "cadence").omega
    table = seat.table()
    assert table.loc["belle", "cadence"] == seat.omega("belle", "cadence")
    assert table.loc["cadence", "belle"] == seat.omega("cadence", "belle")
    assert table.loc["belle", "belle"] is None


def test_play_many_matches_play(seat):
    pros = seat.draw_agents(40, seed=11)
    opps = seat.draw_agents(40, seed=12)
    budgets = numpy.arange(40) % 9
    seeds = numpy.arange(40) + 100
    for strategy in ("defensive", "random", "prudent"):
        batch = seat.play_many(pros, opps, strategy=strategy, budget=budgets, seed=seeds)
        for i in range(40):
            d = seat.play(pros[i], opps[i], strategy=strategy, budget=int(budgets[i]),
                          seed=int(seeds[i]))
            assert batch["winner"][i] == (0 if d.winner == "pro" else 1)
            assert batch["end"][i] == (0 if d.end == "convinced" else 1)
            assert batch["moves"][i] == len(d.nodes)
            assert (batch["spent_pro"][i], batch["spent_opp"][i]) == d.spent
            assert batch["omega"][i] == (0 if d.omega == "pro" else 1)


def test_play_many_arrays_and_threads_give_the_same_results(seat):
    pros = seat.agent_array(seat.draw_agents(300, seed=1))
    opps = seat.agent_array(seat.draw_agents(300, seed=2))
    one = seat.play_many(pros, opps, strategy="random", budget=4, seed=5)
    four = seat.play_many(pros, opps, strategy="random", budget=4, seed=5, threads=4)
    for key in one:
        assert (one[key] == four[key]).all(), key
    bad = pros.copy()
    bad[3, 0] = 10_000
    with pytest.raises(ValueError, match=r"pros\[3\]"):
        seat.play_many(bad, opps)
    with pytest.raises(ValueError, match="shape"):
        seat.play_many(pros[:, :1], opps)
    with pytest.raises(ValueError, match="pairs|pros"):
        seat.play_many(pros[:10], opps)
