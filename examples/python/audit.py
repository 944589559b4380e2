"""A culture audit from Python: who wins under full information, how often a budget makes a
dispute end in concession, and which arguments the losers could not afford.

    PYTHONPATH=build/python python3 examples/python/audit.py examples/boat.culture

1. The omega table of the sample agents (culture.Culture.table).
2. For agents drawn from the population, the share of conceded dialogues per budget and
   strategy (Culture.play_many), and the budget from which it stays under 1%.
3. For the conceded dialogues at one budget, the arguments the loser still held but could not
   afford (Dialogue.unaffordable), most frequent first: the reasons a culture's costs silence.
"""

import argparse
import collections

import numpy

import culture


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("culture", help="the .culture (or .cbin) file to audit")
    parser.add_argument("--agents", type=int, default=40,
                        help="agents drawn from the population (every ordered pair plays)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the drawn agents")
    parser.add_argument("--budgets", type=int, default=30,
                        help="play every budget 0..BUDGETS (default 30)")
    parser.add_argument("--strategies", default="defensive,prudent,cornering",
                        help="comma-separated strategies, as `culture play --strategy`")
    args = parser.parse_args()

    c = culture.compile(args.culture)
    for w in c.warnings:
        print(w, end="")
    print(f"{c.name}: {len(c.features)} features, {len(c.arguments)} arguments, "
          f"{len(c.node_names)} expanded nodes, {len(c.node_attacks)} attacks\n")

    if len(c.agents) > 1:
        print("omega of the sample agents (row: proponent, column: opponent)")
        print(c.table().fillna("-").to_string(), "\n")

    drawn = c.draw_agents(args.agents, seed=args.seed)
    rows = c.agent_array(drawn)
    pro, opp = numpy.nonzero(~numpy.eye(len(drawn), dtype=bool))
    budgets = numpy.arange(args.budgets + 1)
    strategies = args.strategies.split(",")
    print(f"share of conceded dialogues, {len(pro)} ordered pairs of drawn agents")
    print("budget " + "".join(f"{s:>11s}" for s in strategies))
    shares = {}
    for s in strategies:
        shares[s] = [c.play_many(rows[pro], rows[opp], strategy=s, budget=int(g))["end"].mean()
                     for g in budgets]
    for g in budgets[:: max(1, len(budgets) // 10)]:
        print(f"{g:6d} " + "".join(f"{shares[s][g]:11.3f}" for s in strategies))
    for s in strategies:
        fair = [g for g in budgets if all(x < 0.01 for x in shares[s][g:])]
        print(f"{s}: under 1% conceded from budget {fair[0] if fair else 'never (in range)'}")

    g = int(numpy.argmax(shares[strategies[0]]))
    silenced = collections.Counter()
    conceded = 0
    for i, j in zip(pro, opp):
        d = c.play(drawn[i], drawn[j], strategy=strategies[0], budget=g)
        if d.end == "conceded":
            conceded += 1
            silenced.update(n.split(".")[0] for n in d.unaffordable)
    print(f"\nat budget {g} ({strategies[0]}), {conceded} conceded dialogues; the arguments the "
          "losers held but could not afford:")
    for name, count in silenced.most_common(8):
        cost = next(a for a in c.arguments if a.name == name)
        print(f"  {name:24s} {count:6d}  (hypothesis cost {cost.hypothesis_cost}, fact cost "
              f"{cost.fact_cost})")


if __name__ == "__main__":
    main()
