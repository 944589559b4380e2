"""culture.solve over edge lists and networkx graphs."""

import numpy
import pytest

import culture

# a <-> b, b -> c: preferred {a, c} and {b}; grounded {}.
ATTACKS = numpy.array([[0, 1], [1, 0], [1, 2]])


def test_decisions_and_witnesses():
    yes = culture.solve(3, ATTACKS, "DC-PR", arg=2)
    assert yes and list(yes.witness) == [0, 2]
    no = culture.solve(3, ATTACKS, "DS-PR", arg=0)
    assert not no and 0 not in list(no.witness)
    assert not culture.solve(3, ATTACKS, "DC-GR", arg=0)


def test_extensions():
    assert list(culture.solve(3, ATTACKS, "SE-GR")) == []
    preferred = sorted(tuple(e) for e in culture.solve(3, ATTACKS, "EE-PR"))
    assert preferred == [(0, 2), (1,)]
    assert len(culture.solve(3, ATTACKS, "EE-PR", limit=1)) == 1
    assert culture.solve(1, [[0, 0]], "SE-ST") is None  # a self-attacker: no stable extension


def test_bad_input_is_a_clear_error():
    with pytest.raises(ValueError, match="0..2"):
        culture.solve(3, [[0, 3]], "DS-PR", arg=0)
    with pytest.raises(ValueError, match="tasks"):
        culture.solve(3, ATTACKS, "XX-PR", arg=0)
    with pytest.raises(ValueError, match="needs an argument"):
        culture.solve(3, ATTACKS, "DS-PR")
    assert "DS-PR" in culture.tasks()


def test_networkx_graphs():
    nx = pytest.importorskip("networkx")
    g = nx.DiGraph([("a", "b"), ("b", "a"), ("b", "c")])
    assert culture.solve(g, "DC-PR", "c").witness == ["a", "c"]
    assert sorted(map(tuple, culture.solve(g, "EE-PR"))) == [("a", "c"), ("b",)]
    n, edges, names = culture.from_networkx(g)
    assert n == 3 and names == ["a", "b", "c"] and edges.shape == (3, 2)


def test_culture_to_networkx(seat):
    nx = pytest.importorskip("networkx")
    g = seat.to_networkx()
    assert g.number_of_nodes() == len(seat.node_names)
    assert g.number_of_edges() == len(seat.node_attacks)
    assert g.nodes[0]["name"] == "Seat.H.pro" and g.nodes[0]["role"] == "pro"
