"""Python overhead of culture against the same work in C++, measured side by side in one run.

    PYTHONPATH=build/python python3 python/bench/bench_play.py build/bench_python_play \\
        random:1 [--calls 100000] [--repeats 5] [--culture-bin build/culture] [--no-study]

Per repeat, in turn (so that the load of a shared machine falls on every side alike):
  - the C++ loop (bench_python_play: verifier bits, omega and the fast dialogue per call);
  - the same calls from Python, one Culture.play per pair;
  - the same pairs in one Culture.play_many call;
  - unless --no-study: a random study by the CLI (`culture study random`) and by
    culture.study(), and a boat study by `culture sim --trials` and culture.sim(), each with
    one computing thread (digests checked equal).
It prints the medians of CPU time (the process's, or the CLI child's) side by side.
"""

import argparse
import os
import resource
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import numpy

import culture

AGENTS = 64  # as bench_play.cpp
STUDY = dict(trials=40, agents=20, budgets="0..30", seed=1, threads=1)
STUDY_ARGS = ["--trials", "40", "--agents", "20", "--budgets", "0..30", "--seed", "1",
              "--threads", "1", "--quiet"]
SIM = dict(trials=2, strategies=["min_cost", "defensive"], privacy_agents=200,
           privacy_dialogues=2000, seed=1, threads=1)
SIM_ARGS = ["--trials", "2", "--strategies", "min_cost,defensive", "--privacy-agents", "200",
            "--privacy-dialogues", "2000", "--seed", "1", "--threads", "1", "--quiet"]


def cpu_of(fn) -> float:
    """CPU seconds of fn() in this process (every thread); the runner's summary line on
    stderr is dropped, as the CLI's --quiet runs keep only theirs off the terminal."""
    saved = os.dup(2)
    with open(os.devnull, "w") as null:
        os.dup2(null.fileno(), 2)
        try:
            start = time.process_time()
            fn()
            return time.process_time() - start
        finally:
            os.dup2(saved, 2)
            os.close(saved)


def child_cpu_of(args) -> float:
    """CPU seconds of a child process (user + system)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(args, check=True, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def digest(cli: str, out: Path) -> str:
    return subprocess.run([cli, "export-results", str(out), "--digest"], check=True,
                          capture_output=True, text=True).stdout.strip()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("cpp_bench")
    parser.add_argument("culture")
    parser.add_argument("--calls", type=int, default=100_000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--strategy", default="defensive")
    parser.add_argument("--budget", type=int, default=10)
    parser.add_argument("--culture-bin", default=str(Path(__file__).resolve().parents[2] /
                                                     "build" / "culture"))
    parser.add_argument("--no-study", action="store_true")
    args = parser.parse_args()
    root = Path(__file__).resolve().parents[2]

    if args.culture.startswith("random:"):  # bench_dialogue's culture is random:1
        c = culture.random_culture(int(args.culture[len("random:"):]))
    else:
        c = culture.compile(args.culture)
    agents = c.draw_agents(AGENTS, seed=1)
    pairs = [(agents[i % AGENTS], agents[(i + 1) % AGENTS]) for i in range(args.calls)]
    play, strategy, budget = c.play, args.strategy, args.budget

    def loop():
        for pro, opp in pairs:
            play(pro, opp, strategy, budget)
    loop()  # warm: the context and strategies are built on the first call
    rows = c.agent_array(agents)
    index = numpy.arange(args.calls) % AGENTS
    pros, opps = rows[index], rows[(index + 1) % AGENTS]
    boat = root / "examples" / "boat.culture"
    boat_culture = culture.compile(boat)

    times = {k: [] for k in ("cpp", "play", "batch", "study_cli", "study_py", "sim_cli",
                             "sim_py")}
    digests = set()
    for _ in range(args.repeats):
        cpp = subprocess.run([args.cpp_bench, args.culture, "--calls", str(args.calls),
                              "--repeats", "1", "--strategy", args.strategy, "--budget",
                              str(args.budget)], capture_output=True, text=True,
                             check=True).stdout
        times["cpp"].append(float(cpp.split("C++ play: ")[1].split(" ns")[0]))
        times["play"].append(cpu_of(loop) * 1e9 / args.calls)
        times["batch"].append(cpu_of(lambda: c.play_many(pros, opps, strategy, budget)) * 1e9 /
                              args.calls)
        if args.no_study:
            continue
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            times["study_cli"].append(child_cpu_of(
                [args.culture_bin, "study", "random", "--out", str(tmp / "cli"), *STUDY_ARGS]))
            times["study_py"].append(cpu_of(
                lambda: culture.study("random", out=tmp / "py", **STUDY)))
            digests.add(("study", digest(args.culture_bin, tmp / "cli"),
                         digest(args.culture_bin, tmp / "py")))
            times["sim_cli"].append(child_cpu_of(
                [args.culture_bin, "sim", str(boat), "--out", str(tmp / "simcli"), *SIM_ARGS]))
            times["sim_py"].append(cpu_of(
                lambda: culture.sim(boat_culture, out=tmp / "simpy", **SIM)))
            digests.add(("sim", digest(args.culture_bin, tmp / "simcli"),
                         digest(args.culture_bin, tmp / "simpy")))
    m = {k: statistics.median(v) for k, v in times.items() if v}

    print(f"culture {c.name}: {len(c.node_names)} nodes, {len(c.node_attacks)} attacks; "
          f"{args.calls} calls; medians of {args.repeats} interleaved repeats, CPU time; "
          f"load {os.getloadavg()[0]:.1f}")
    print(f"C++ loop              {m['cpp']:8.0f} ns per dialogue")
    print(f"Python Culture.play   {m['play']:8.0f} ns per call   (+{m['play'] - m['cpp']:.0f} ns)")
    print(f"Python play_many      {m['batch']:8.0f} ns per pair   "
          f"({100 * (m['batch'] / m['cpp'] - 1):+.1f}%)")
    if not args.no_study:
        same = all(a == b for _, a, b in digests)
        print(f"study random (40 trials x 20 agents, budgets 0..30, 1 thread): CLI "
              f"{m['study_cli']:.3f} s, culture.study {m['study_py']:.3f} s "
              f"({100 * (m['study_py'] / m['study_cli'] - 1):+.1f}%)")
        print(f"boat study (2 trials x 2 strategies, 2x2000 privacy dialogues, 1 thread): CLI "
              f"{m['sim_cli']:.3f} s, culture.sim {m['sim_py']:.3f} s "
              f"({100 * (m['sim_py'] / m['sim_cli'] - 1):+.1f}%)")
        print(f"digests equal: {same}")


if __name__ == "__main__":
    main()
