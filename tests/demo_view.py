#!/usr/bin/env python3
"""Prints a compiled culture (`culture export --format json` on stdin) for tests/demo.sh: the
arguments with their sentences, costs and what they override, then the expansion (every node
of a small culture, the four nodes of one argument of a large one)."""

import json
import os
import sys
import textwrap

BOLD, DIM, OFF = (os.environ.get(k, "") for k in ("bold", "dim", "off"))


def main() -> None:
    c = json.load(sys.stdin)
    args, nodes, node_attacks = c["arguments"], c["nodes"], c["node_attacks"]
    by_id = {n["id"]: n for n in nodes}
    overrides = {}
    for attacker, target in c["attacks"]:
        overrides.setdefault(attacker, []).append(target)
    motions = sum(1 for a in args if a["motion"])
    print(f"{BOLD}{c['culture']}{OFF}: {c.get('description') or ''}")
    print(f"  {len(c['features'])} features, {len(args)} arguments ({motions} motion), "
          f"{len(c['attacks'])} attacks, accounting {c['accounting']}")
    print(f"  alteroceptive expansion: {BOLD}{len(nodes)} arguments, "
          f"{len(node_attacks)} attacks{OFF}")
    print()

    width = max(len(a["name"]) for a in args) + 3
    per_feature = c["accounting"] == "per_feature"
    feature_cost = {f["name"]: f.get("cost", 0) for f in c["features"]}
    print(f"  {DIM}{'argument':<{width}}{'cost':>5}  sentence{OFF}")
    indent = " " * (width + 9)
    for a in args:
        discloses = a.get("hypothesis_discloses", [])
        if per_feature:
            # Per-feature accounting charges the features disclosed, once each.
            cost = str(sum(feature_cost[f] for f in discloses))
        else:
            cost = str(a.get("hypothesis_cost", 0))
            if not a["motion"] and a.get("fact_cost") != a.get("hypothesis_cost"):
                cost = f"{a['hypothesis_cost']}/{a['fact_cost']}"
        name = a["name"] + (" *" if a["motion"] else "")
        print(f"  {name:<{width}}{cost:>5}  \"{a['sentence']}\"")
        details = []
        if a["name"] in overrides:
            details.append("overrides " + ", ".join(overrides[a["name"]]))
        if discloses:
            details.append("discloses " + ", ".join(
                f"{f} ({feature_cost[f]})" if per_feature else f for f in discloses))
        for line in textwrap.wrap("; ".join(details), 98 - len(indent)):
            print(f"{indent}{DIM}{line}{OFF}")
    if per_feature:
        print(f"  {DIM}* motion; cost: the disclosed features' costs (per-feature accounting){OFF}")
    else:
        print(f"  {DIM}* motion; cost H/F where the hypothesis and the fact cost differently{OFF}")
    print()

    attacked = {}
    for attacker, target in node_attacks:
        attacked.setdefault(attacker, []).append(by_id[target]["name"])
    shown = nodes
    if len(nodes) > 12:
        example = args[1]["name"]
        shown = [n for n in nodes if n["argument"] == example]
        print(f"  the four expanded arguments of {example} (of {len(nodes)}):")
    node_width = max(len(n["name"]) for n in shown) + 2
    for n in shown:
        kind = f"{n['form']:<10} {n['role']:<3}"
        targets = ", ".join(attacked.get(n["id"], [])) or "nothing"
        print(f"  {n['name']:<{node_width}}{DIM}{kind}{OFF}  attacks {targets}")


if __name__ == "__main__":
    main()
