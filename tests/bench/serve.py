#!/usr/bin/env python3
"""Per-request time of `culture serve`: N `play` requests on boat.culture in one session.

  serve.py CULTURE EXAMPLES_DIR [--requests N] [--repeats R]

Each repeat runs one session (a compile, then N plays cycling over the ordered pairs of the
culture's agents at budget 20, defensive) and divides the server's CPU time (user + system,
from the kernel's accounting of the child) beyond the compile-only session by N. Prints the
median over the repeats, in microseconds per request.
"""

import argparse
import json
import os
import statistics
import subprocess


def session_cpu(culture, lines):
    data = ("\n".join(lines) + "\n").encode()
    before = os.times()
    p = subprocess.run([culture, "serve"], input=data, capture_output=True, check=True)
    after = os.times()
    answers = p.stdout.decode().splitlines()
    if len(answers) != len(lines) or any('"ok":false' in a for a in answers):
        raise SystemExit(f"bench serve: a request failed: {answers[:3]}")
    return (after.children_user - before.children_user) + (
        after.children_system - before.children_system)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("culture")
    ap.add_argument("examples")
    ap.add_argument("--requests", type=int, default=50000)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    compile_line = json.dumps({"op": "compile", "file": f"{args.examples}/boat.culture"})
    agents = json.loads(subprocess.run([args.culture, "serve"], input=compile_line + "\n",
                                       capture_output=True, text=True,
                                       check=True).stdout)["agents"]
    pairs = [(a, b) for a in agents for b in agents if a != b]
    plays = [json.dumps({"op": "play", "pro": a, "opp": b, "budget": 20})
             for a, b in (pairs[i % len(pairs)] for i in range(args.requests))]
    per_request = []
    for _ in range(args.repeats):
        base = session_cpu(args.culture, [compile_line])
        full = session_cpu(args.culture, [compile_line] + plays)
        per_request.append((full - base) / args.requests * 1e6)
    print(f"culture serve: play on boat.culture ({len(agents)} agents, budget 20, defensive): "
          f"median {statistics.median(per_request):.1f} us CPU per request over {args.repeats} "
          f"sessions of {args.requests} requests (min {min(per_request):.1f}, max "
          f"{max(per_request):.1f})")


if __name__ == "__main__":
    main()
