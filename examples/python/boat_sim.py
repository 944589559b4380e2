"""The boat simulator from Python: one trial's trajectories and a small boat study's unfairness.

    PYTHONPATH=build/python python3 examples/python/boat_sim.py --out /tmp/boat_sim.png

1. One trial of the head-on parade at budget g = 10 (culture.sim, as `culture sim
   examples/boat.culture --budget 10`): the boat whose three paths differ most (objective plus
   subjective unfairness, discrete Frechet distances), drawn from the trial's trajectories
   DataFrame.
2. A small boat study (culture.sim(trials=N, out=...), as `culture sim --trials N`) and the
   report's summary table (Results.report()["summary"], the numbers of `culture report`): per
   strategy, the mean objective and subjective unfairness per boat with their 99% intervals.
"""

import argparse
import tempfile
import time
from pathlib import Path

import culture

ROOT = Path(__file__).resolve().parents[2]
RUNS = {"nominal": ("-", "Nominal (the dialogue's winner)"),
        "subjective": ("--", "Subjective (a conceding loser keeps its course)"),
        "objective": (":", "Objective (omega's winner)")}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--culture", default=str(ROOT / "examples" / "boat.culture"),
                        help="the culture the boats argue (default examples/boat.culture)")
    parser.add_argument("--trials", type=int, default=4, help="trials of the boat study")
    parser.add_argument("--budget", type=int, default=10,
                        help="g per boat (the culture's own, 60, leaves nothing conceded)")
    parser.add_argument("--threads", type=int, default=2, help="threads of the study")
    parser.add_argument("--out", default="boat_sim.png", help="the figure (PNG)")
    args = parser.parse_args()
    c = culture.compile(args.culture)

    t = culture.sim(c, strategy="min_cost", budget=args.budget)
    # the boat whose three paths differ most: the largest Frechet(N, O) + Frechet(N, S)
    boat = int((t.boats.objective_unfairness + t.boats.subjective_unfairness).idxmax())
    print(t)
    print(t.runs[["steps", "arrived", "collisions", "min_separation"]].to_string())
    print(f"boat {boat}: objective unfairness {t.boats.objective_unfairness[boat]:.1f} m, "
          f"subjective {t.boats.subjective_unfairness[boat]:.1f} m")

    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        r = culture.sim(c, trials=args.trials, out=out, threads=args.threads, budget=args.budget,
                        privacy_dialogues=0, progress=True)
        print(f"{r} in {time.perf_counter() - start:.1f} s, digest {r.digest}")
        summary = r.report()["summary"]
    print(summary[summary.metric.str.contains("unfairness")].to_string(index=False))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5),
                                      gridspec_kw={"width_ratios": [1.6, 1]})
    traj = t.trajectories
    for run, (style, label) in RUNS.items():
        path = traj[(traj.run == run) & (traj.boat == boat)]
        left.plot(path.x / 1000, path.y, style, label=label)
    left.set(xlabel="x (km)", ylabel="y (m): the lateral axis exaggerated",
             title=f"Trial 0, min_cost, g = {args.budget}: boat {boat}'s three paths "
                   f"(Frechet N-O {t.boats.objective_unfairness[boat]:.0f} m, "
                   f"N-S {t.boats.subjective_unfairness[boat]:.0f} m)")
    left.legend(fontsize=8, loc="best")
    left.grid(alpha=0.3)

    metrics = ["objective_unfairness", "subjective_unfairness"]
    strategies = list(dict.fromkeys(summary.strategy))
    width = 0.38
    for k, metric in enumerate(metrics):
        rows = summary[summary.metric == metric].set_index("strategy").loc[strategies]
        x = [i + (k - 0.5) * width for i in range(len(strategies))]
        right.bar(x, rows["mean"], width, yerr=[rows["mean"] - rows["low"],
                                                rows["high"] - rows["mean"]],
                  capsize=3, label=metric.replace("_", " ") + " (m)")
    right.set_xticks(range(len(strategies)), strategies)
    right.set(ylabel="mean per boat (m), 99% interval",
              title=f"Boat study: {args.trials} trials per strategy, g = {args.budget}")
    right.legend(fontsize=8)
    right.grid(alpha=0.3, axis="y")
    fig.suptitle(f"{c.name}: speedboats negotiating right of way (culture.sim)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
