"""culture.solve: the argumentation engine of `culture solve` over edge lists or networkx graphs."""

from __future__ import annotations

import dataclasses
from typing import Any, Hashable, Optional, Sequence, Union

from . import _culture


@dataclasses.dataclass(frozen=True)
class Decision:
    """The answer to a DC-* or DS-* task: ``accepted`` (YES / NO) and the witness `culture solve`
    prints after a DC YES or a DS NO (an extension containing, resp. lacking, the argument),
    else None. Truthy when accepted."""
    accepted: bool
    witness: Optional[Any]

    def __bool__(self) -> bool:
        return self.accepted


def tasks() -> list[str]:
    """The ICCMA tasks solve() takes ("DC-CO", "DS-PR", "SE-ST", "EE-PR", ...)."""
    return _culture.tasks()


def _is_graph(value) -> bool:
    return hasattr(value, "nodes") and hasattr(value, "edges") and hasattr(value, "is_directed")


def solve(n_args: Union[int, Any], attacks: Any = None, task: Optional[str] = None,
          arg: Optional[Union[int, Hashable]] = None, limit: Optional[int] = None):
    """Solves an ICCMA task, as `culture solve -p TASK` does.

    n_args, attacks: the framework: arguments 0..n_args-1 and an (m, 2) array (or list of
        pairs) of (attacker, target). Or a networkx.DiGraph first, then the task and arg
        (solve(graph, "DS-PR", "a")): its edges are the attacks, and arg and the extensions
        are the graph's nodes.
    task: "DC-PR", "DS-ST", "SE-CO", "EE-PR", ... (culture.tasks()).
    arg: the queried argument of a DC-* or DS-* task.
    limit: for EE-*, stop after this many extensions.

    Returns a Decision for DC/DS, an extension (ascending uint32 array, or a list of nodes for a
    graph) or None for SE, and a list of extensions for EE. Argument ids are 0-based here; i23
    files and `culture solve`'s output count from 1.
    """
    if _is_graph(n_args):
        graph = n_args
        if isinstance(attacks, str):  # solve(graph, "DS-PR", "a")
            task, arg = attacks, (task if arg is None else arg)
        if task is None:
            raise ValueError("task: an ICCMA task name (culture.tasks())")
        names, n, edges = _graph_edges(graph)
        index = {node: i for i, node in enumerate(names)}
        if arg is not None and arg not in index:
            raise ValueError(f"arg: {arg!r} is not a node of the graph")
        answer = _culture.solve(n, edges, task, None if arg is None else index[arg], limit)
        return _relabel(answer, names)
    if task is None:
        raise ValueError("task: an ICCMA task name (culture.tasks())")
    if attacks is None:
        attacks = []
    import numpy
    edges = numpy.asarray(attacks, dtype=numpy.int64).reshape(-1, 2) if len(attacks) else \
        numpy.zeros((0, 2), dtype=numpy.int64)
    answer = _culture.solve(int(n_args), edges, task, arg, limit)
    if isinstance(answer, tuple):
        return Decision(bool(answer[0]), answer[1])
    return answer


def _graph_edges(graph):
    import numpy
    names = list(graph.nodes)
    index = {node: i for i, node in enumerate(names)}
    edges = numpy.array([(index[a], index[b]) for a, b in graph.edges], dtype=numpy.int64)
    return names, len(names), edges.reshape(-1, 2)


def _relabel(answer, names: Sequence):
    def ext(e):
        return None if e is None else [names[int(i)] for i in e]
    if isinstance(answer, tuple):
        return Decision(bool(answer[0]), ext(answer[1]))
    if isinstance(answer, list):
        return [ext(e) for e in answer]
    return ext(answer)


def to_networkx(source, attacks: Any = None):
    """A networkx.DiGraph of a Culture's expansion (nodes: ids 0..n-1 with ``name``,
    ``argument``, ``fact``, ``role``, ``cost``; edges: attacks), or of (n_args, attacks)."""
    import networkx
    graph = networkx.DiGraph()
    if isinstance(source, _culture.Culture):
        nodes = source.nodes
        for i, name in enumerate(source.node_names):
            graph.add_node(i, name=name, argument=int(nodes.argument[i]),
                           fact=bool(nodes.fact[i]), role="pro" if nodes.role[i] == 0 else "opp",
                           cost=int(nodes.cost[i]))
        graph.add_edges_from((int(a), int(b)) for a, b in source.node_attacks)
        return graph
    graph.add_nodes_from(range(int(source)))
    graph.add_edges_from((int(a), int(b)) for a, b in ([] if attacks is None else attacks))
    return graph


def from_networkx(graph):
    """(n_args, attacks, names): a networkx directed graph as solve()'s edge list, names[i]
    being the node numbered i."""
    names, n, edges = _graph_edges(graph)
    return n, edges, names
