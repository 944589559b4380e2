"""Python overhead of Culture.play and Culture.play_many against the same work in C++.

    PYTHONPATH=build/python python3 python/bench/bench_play.py build/bench_python_play \\
        examples/boat.culture [--calls 100000] [--repeats 5]

Runs the C++ loop (bench_python_play: verifier bits, omega and the fast dialogue per call) and
the same calls from Python, on the same culture and the same 64 drawn agents (seed 1), and
prints the medians of CPU time side by side.
"""

import argparse
import statistics
import subprocess
import time

import numpy

import culture

AGENTS = 64  # as bench_play.cpp


def per_call_ns(fn, calls: int, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.process_time()
        fn()
        times.append((time.process_time() - start) * 1e9 / calls)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("cpp_bench")
    parser.add_argument("culture")
    parser.add_argument("--calls", type=int, default=100_000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--strategy", default="defensive")
    parser.add_argument("--budget", type=int, default=10)
    args = parser.parse_args()

    cpp = subprocess.run([args.cpp_bench, args.culture, "--calls", str(args.calls), "--repeats",
                          str(args.repeats), "--strategy", args.strategy, "--budget",
                          str(args.budget)], capture_output=True, text=True, check=True).stdout
    cpp_ns = float(cpp.split("C++ play: ")[1].split(" ns")[0])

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
    py_ns = per_call_ns(loop, args.calls, args.repeats)

    rows = c.agent_array(agents)
    index = numpy.arange(args.calls) % AGENTS
    pros, opps = rows[index], rows[(index + 1) % AGENTS]
    batch_ns = per_call_ns(lambda: c.play_many(pros, opps, strategy, budget), args.calls,
                           args.repeats)

    print(f"culture {c.name}: {len(c.node_names)} nodes, {len(c.node_attacks)} attacks; "
          f"{args.calls} calls, median of {args.repeats}, CPU time")
    print(f"C++ loop              {cpp_ns:8.0f} ns per dialogue")
    print(f"Python Culture.play   {py_ns:8.0f} ns per call   (+{py_ns - cpp_ns:.0f} ns)")
    print(f"Python play_many      {batch_ns:8.0f} ns per pair   "
          f"({100 * (batch_ns / cpp_ns - 1):+.1f}%)")


if __name__ == "__main__":
    main()
