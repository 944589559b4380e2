#!/usr/bin/env python3
"""The exports of every example, fed to the neighbours' tools, agree with `culture solve`.

  interchange.py CULTURE EXAMPLES_DIR WORK_DIR

  apx        clingo (Debian's gringo package) with ASPARTIX-style encodings written here:
             the grounded extension (cautious consequences of the complete extensions) and every
             preferred extension (subset-maximal admissible sets, domain heuristic); compared
             with `culture solve` SE-GR, and DC-PR / DS-PR for every argument, SE-PR.
  i23        with --names: no comment line at all (a strict ICCMA 2023 reader), the names in
             the side file; solved by `culture solve` as the reference.
  tgf        read back by `culture solve -fo tgf`: the same grounded extension.
  graphml,   read by networkx (read_graphml, node_link_graph): the same nodes and attacks as
  node-link  the i23, and the grounded extension computed on the networkx graph agrees.
A tool that Debian lacks here is skipped with a message; the test fails if none could run.
"""

import inspect
import json
import pathlib
import shutil
import subprocess
import sys

# Admissible sets: conflict-free, and every member defended against each attacker.
ADMISSIBLE = """
in(X) :- arg(X), not out(X).
out(X) :- arg(X), not in(X).
:- in(X), in(Y), att(X,Y).
defeated(X) :- in(Y), att(Y,X).
undefended(X) :- att(Y,X), not defeated(Y).
:- in(X), undefended(X).
#show in/1.
"""
# Complete: also every defended argument is in.
COMPLETE = ADMISSIBLE + ":- out(X), not undefended(X).\n"
# Preferred: subset-maximal admissible sets, with --heuristic=Domain --enum-mode=domRec.
PREFERRED = ADMISSIBLE + "#heuristic in(X) : arg(X). [1,true]\n"


def run(argv, **kw):
    return subprocess.run(argv, capture_output=True, text=True, timeout=120, **kw)


def fail(message):
    print(f"interchange: FAIL: {message}")
    sys.exit(1)


def asp_name(term):
    """An ASP term of the apx export back to the node name ("Seat.H.pro" -> Seat.H.pro)."""
    if term.startswith('"'):
        return term[1:-1].replace('\\"', '"').replace("\\\\", "\\")
    return term


def clingo_models(program, apx, *options):
    p = run(["clingo", "--outf=2", "-", str(apx), "0", *options], input=program)
    if p.returncode not in (10, 30):  # SAT, SAT and exhausted
        fail(f"clingo on {apx} exited {p.returncode}: {p.stderr.strip()}")
    calls = json.loads(p.stdout)["Call"]
    witnesses = calls[-1].get("Witnesses", [])
    return [{asp_name(atom[3:-1]) for atom in w.get("Value", [])} for w in witnesses]


def solve(culture, task, path, fmt, arg=None):
    argv = [culture, "solve", "-p", task, "-f", str(path), "-fo", fmt]
    if arg is not None:
        argv += ["-a", str(arg)]
    p = run(argv)
    if p.returncode != 0:
        fail(f"{' '.join(argv)} exited {p.returncode}: {p.stderr.strip()}")
    return p.stdout.split()


def grounded_of(names, attacks):
    """The grounded extension by its fixpoint, on any graph given as names and (a, b) pairs."""
    attackers = {n: set() for n in names}
    for a, b in attacks:
        attackers[b].add(a)
    inside, defeated = set(), set()
    while True:
        grown = {n for n in names if n not in inside and attackers[n] <= defeated}
        if not grown:
            return inside
        inside |= grown
        defeated |= {b for a, b in attacks if a in inside}


def main():
    culture, examples, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    have_clingo = shutil.which("clingo") is not None
    try:
        import networkx
    except ImportError:
        networkx = None
    if not have_clingo:
        print("interchange: no clingo here (apt-get install gringo): the apx checks are skipped")
    if networkx is None:
        print("interchange: no networkx here (apt-get install python3-networkx): skipped")
    if not have_clingo and networkx is None:
        fail("neither clingo nor networkx is installed: nothing was checked")
    checked = 0
    for source in sorted(examples.glob("*.culture")):
        stem = work / source.stem
        exports = {}
        for fmt, suffix in [("apx", "apx"), ("tgf", "tgf"), ("graphml", "graphml"),
                            ("node-link", "json")]:
            exports[fmt] = stem.with_suffix("." + suffix)
            p = run([culture, "export", "--format", fmt, str(source), "-o", str(exports[fmt])])
            if p.returncode != 0:
                fail(f"export --format {fmt} {source.name}: {p.stderr.strip()}")
        i23, names_file = stem.with_suffix(".i23"), stem.with_suffix(".names")
        p = run([culture, "export", "--format", "i23", "--names", str(names_file), str(source),
                 "-o", str(i23)])
        if p.returncode != 0:
            fail(f"export --names {source.name}: {p.stderr.strip()}")
        lines = i23.read_text().splitlines()
        n = int(lines[0].split()[2])
        attacks_ids = []
        for line in lines[1:]:
            a, b = line.split()  # a comment line would fail here, as in a strict reader
            attacks_ids.append((int(a), int(b)))
        names = {}
        for line in names_file.read_text().splitlines():
            i, name = line.split(" ", 1)
            names[int(i)] = name
        if sorted(names) != list(range(1, n + 1)):
            fail(f"{names_file.name}: not one name per id 1..{n}")
        all_names = set(names.values())
        attacks = {(names[a], names[b]) for a, b in attacks_ids}
        grounded = {names[int(i)] for i in solve(culture, "SE-GR", i23, "i23")[1:]}
        if grounded != grounded_of(all_names, attacks):
            fail(f"{source.name}: culture's grounded extension differs from the fixpoint")
        tgf_grounded = solve(culture, "SE-GR", exports["tgf"], "tgf")[1:]
        if tgf_grounded != solve(culture, "SE-GR", i23, "i23")[1:]:
            fail(f"{source.name}: the tgf export solves to another grounded extension")
        if have_clingo:
            apx = exports["apx"]
            cautious = clingo_models(COMPLETE, apx, "--enum-mode=cautious")
            if not cautious or cautious[-1] != grounded:
                fail(f"{source.name}: clingo's grounded {sorted(cautious[-1] if cautious else [])}"
                     f" != culture's {sorted(grounded)}")
            preferred = clingo_models(PREFERRED, apx, "--heuristic=Domain", "--enum-mode=domRec")
            if not preferred:
                fail(f"{source.name}: clingo found no preferred extension")
            credulous = set().union(*preferred)
            sceptical = set.intersection(*preferred)
            se_pr = {names[int(i)] for i in solve(culture, "SE-PR", i23, "i23")[1:]}
            if se_pr not in preferred:
                fail(f"{source.name}: culture's SE-PR {sorted(se_pr)} is none of clingo's "
                     f"{len(preferred)} preferred extensions")
            for i, name in names.items():
                for task, expected in (("DC-PR", name in credulous), ("DS-PR", name in sceptical)):
                    answer = solve(culture, task, i23, "i23", i)[0]
                    if answer != ("YES" if expected else "NO"):
                        fail(f"{source.name}: {task} {name}: culture says {answer}, clingo's "
                             f"{len(preferred)} preferred extensions say {expected}")
            checked += 1
        if networkx is not None:
            data = json.loads(exports["node-link"].read_text())
            # networkx 3.4 reads "edges" unless told "links" (the key of 2.x and of D3).
            link_key = ({"edges": "links"} if "edges" in
                        inspect.signature(networkx.node_link_graph).parameters else {})
            for graph in (networkx.read_graphml(exports["graphml"]),
                          networkx.node_link_graph(data, **link_key)):
                if not graph.is_directed() or set(graph.nodes) != all_names:
                    fail(f"{source.name}: networkx reads other nodes than the i23's")
                if set(graph.edges) != attacks:
                    fail(f"{source.name}: networkx reads other attacks than the i23's")
                if grounded_of(set(graph.nodes), set(graph.edges)) != grounded:
                    fail(f"{source.name}: the grounded extension on networkx's graph differs")
            checked += 1
        print(f"interchange: {source.name}: {n} nodes, {len(attacks)} attacks agree")
    print(f"interchange: {checked} checks passed")


if __name__ == "__main__":
    main()
