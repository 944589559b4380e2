"""The paper's subjective-loss curves (its Figure "l_SL against the budget"), from Python.

A small random study, notebook style: for a few of the paper's random cultures (50 arguments,
400 attack samples, the authors' convention), 50 agents drawn from each, every ordered pair
disputes the motion at every budget 0..59 under each strategy. The share of dialogues that end
conceded (l_SL = 1 for the loser: agree to disagree) falls with the budget; the share whose
winner differs from omega (l_OL) is drawn beside it.

    PYTHONPATH=build/python python3 examples/python/subjective_loss.py --out /tmp/sl.png

Each cell is culture.Culture.play_many over NumPy arrays: the engine of `culture study`.
"""

import argparse
import time

import numpy

import culture

STRATEGIES = ["random", "min_cost", "offensive", "defensive"]
BUDGETS = numpy.arange(60)


def study(cultures: int, agents: int, threads: int):
    """l_SL and l_OL per strategy and budget, averaged over every pair of every culture."""
    conceded = {s: numpy.zeros(len(BUDGETS)) for s in STRATEGIES}
    wrong = {s: numpy.zeros(len(BUDGETS)) for s in STRATEGIES}
    dialogues = 0
    for seed in range(1, cultures + 1):
        c = culture.random_culture(seed)
        rows = c.agent_array(c.draw_agents(agents, seed=1, trial=seed))
        pro, opp = numpy.nonzero(~numpy.eye(agents, dtype=bool))  # every ordered pair
        pros = numpy.repeat(rows[pro], len(BUDGETS), axis=0)
        opps = numpy.repeat(rows[opp], len(BUDGETS), axis=0)
        budget = numpy.tile(BUDGETS, len(pro))
        seeds = numpy.repeat(pro * agents + opp, len(BUDGETS))
        # omega depends on the pair only: computed once per pair, not once per budget.
        omega = numpy.repeat(c.play_many(rows[pro], rows[opp], threads=threads)["omega"],
                             len(BUDGETS))
        for s in STRATEGIES:
            r = c.play_many(pros, opps, strategy=s, budget=budget, seed=seeds, omega=False,
                            threads=threads)
            conceded[s] += numpy.bincount(budget, weights=r["end"], minlength=len(BUDGETS))
            wrong[s] += numpy.bincount(budget, weights=r["winner"] != omega,
                                       minlength=len(BUDGETS))
            dialogues += len(budget)
    per_budget = cultures * agents * (agents - 1)
    return ({s: v / per_budget for s, v in conceded.items()},
            {s: v / per_budget for s, v in wrong.items()}, dialogues)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cultures", type=int, default=12,
                        help="random cultures (seeds 1..N), their dialogues pooled")
    parser.add_argument("--agents", type=int, default=50,
                        help="agents drawn per culture (every ordered pair plays)")
    parser.add_argument("--threads", type=int, default=2, help="threads of play_many")
    parser.add_argument("--out", default="subjective_loss.png", help="the figure (PNG)")
    args = parser.parse_args()

    start = time.perf_counter()
    sl, ol, n = study(args.cultures, args.agents, args.threads)
    seconds = time.perf_counter() - start
    print(f"{n} dialogues in {seconds:.1f} s ({n / seconds / 1e6:.2f} M/s)")
    for s in STRATEGIES:
        print(f"{s:10s} l_SL at g=0,10,30: {sl[s][0]:.3f} {sl[s][10]:.3f} {sl[s][30]:.3f}   "
              f"l_OL: {ol[s][0]:.3f} {ol[s][10]:.3f} {ol[s][30]:.3f}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4), sharex=True)
    for s in STRATEGIES:
        left.plot(BUDGETS, sl[s], label=s)
        right.plot(BUDGETS, ol[s], label=s)
    left.set(xlabel="privacy budget g", ylabel="subjective loss $l_{SL}$ (share conceded)",
             title="Subjective unfairness falls with the budget")
    right.set(xlabel="privacy budget g", ylabel="objective loss $l_{OL}$ (winner ≠ ω)",
              title="Objective unfairness")
    for ax in (left, right):
        ax.grid(alpha=0.3)
        ax.set_ylim(bottom=0)
    left.legend(title="strategy")
    fig.suptitle(f"{args.cultures} random cultures × {args.agents * (args.agents - 1)} ordered "
                 f"pairs (50 arguments, authors' convention)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
