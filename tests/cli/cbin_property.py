#!/usr/bin/env python3
"""Property: a culture that `check` accepts plays the same from its `.cbin` as from source.

Generates N random cultures (seeded, so a failure is reproducible with --seed and --count 1):
int, bool and enum features with costs, defaults, units; motions and arguments with
hypotheses and facts over `self` and `other` (comparisons, arithmetic, `in` ranges, `if`,
`implies`, enum values), helpers (`def`), attacks including ranges, `below` and `except`, and
agents. A culture `build` rejects must be rejected cleanly (exit 1, no internal error). For each
accepted one it plays a random pair of its agents, with a random strategy and seed (and
sometimes --json), from the source and from the `.cbin`, and requires the same stdout and exit
status (stderr differs by design: compiling from source prints the warnings).

    cbin_property.py path/to/culture [--count 200] [--seed 1]
"""

import argparse
import random
import subprocess
import sys
import tempfile
from pathlib import Path

STRATEGIES = ["random", "min_cost", "offensive", "defensive", "cornering", "prudent", "assured"]


class Gen:
    def __init__(self, rng: random.Random):
        self.rng = rng
        self.features = []  # (name, kind, domain): kind int -> (lo, hi), enum -> values, bool

    def feature_decls(self):
        r = self.rng
        lines = []
        for i in range(r.randint(1, 4)):
            name = f"f{i}"
            kind = r.choice(["int", "int", "bool", "enum"])
            cost = f" cost {r.randint(0, 5)}" if r.random() < 0.7 else ""
            if kind == "int":
                lo = r.randint(-5, 5)
                hi = lo + r.randint(0, 40)
                default = f" default {r.randint(lo, hi)}" if r.random() < 0.3 else ""
                unit = ' unit "kg", "kgs"' if r.random() < 0.2 else ""
                lines.append(f"feature {name}: int {lo}..{hi}{cost}{default}{unit}")
                self.features.append((name, "int", (lo, hi)))
            elif kind == "bool":
                lines.append(f"feature {name}: bool{cost}")
                self.features.append((name, "bool", None))
            else:
                values = [f"v{i}_{k}" for k in range(r.randint(2, 4))]
                lines.append(f"feature {name}: enum {{ {', '.join(values)} }}{cost}")
                self.features.append((name, "enum", values))
        return lines

    def operand(self, feature, who):
        return f"{who}.{feature[0]}"

    def comparison(self, who_options):
        r = self.rng
        f = r.choice(self.features)
        name, kind, domain = f
        a = self.operand(f, r.choice(who_options))
        if kind == "int":
            lo, hi = domain
            choice = r.random()
            if choice < 0.4:
                b = self.operand(f, r.choice(who_options))
                if r.random() < 0.3:
                    b = f"{b} + {r.randint(0, 3)}"
            elif choice < 0.6:
                x = r.randint(lo, hi)
                return f"{a} in {x}..{min(hi, x + r.randint(0, 10))}"
            else:
                b = str(r.randint(lo, hi))
            return f"{a} {r.choice(['<', '<=', '>', '>=', '==', '!='])} {b}"
        if kind == "bool":
            return a if r.random() < 0.5 else f"not {a}"
        op = r.choice(["==", "!=", "<", ">="])
        return f"{a} {op} {r.choice(domain)}"

    def expr(self, who_options, depth=0):
        r = self.rng
        if depth >= 2 or r.random() < 0.4:
            return self.comparison(who_options)
        form = r.random()
        left = self.expr(who_options, depth + 1)
        right = self.expr(who_options, depth + 1)
        if form < 0.35:
            return f"({left} and {right})"
        if form < 0.7:
            return f"({left} or {right})"
        if form < 0.85:
            return f"({left} implies {right})"
        return f"(if {left} then {right} else {self.comparison(who_options)})"

    def culture(self, index):
        r = self.rng
        lines = [f'culture random{index} "a random culture"']
        if r.random() < 0.3:
            lines.append(f"accounting {r.choice(['per_argument', 'per_feature'])}")
        if r.random() < 0.3:
            lines.append(f"budget {r.randint(0, 30)}")
        lines += self.feature_decls()
        helper = None
        if r.random() < 0.4:
            helper = "h"
            lines.append(f"def h(x: int) = x * 2 + 1")
        motions = [f"M{k}" for k in range(r.randint(1, 2))]
        for m in motions:
            lines.append(f'motion {m} "motion {m}"')
        arguments = []
        n = r.randint(1, 8)
        for k in range(n):
            name = f"A{k}"
            targets = [t for t in motions + arguments if t != name]
            body = []
            if r.random() < 0.5:
                body.append(f"    hypothesis: {self.expr(['self'])}")
            fact = self.expr(["self", "other"])
            if helper and r.random() < 0.3:
                ints = [f for f in self.features if f[1] == "int"]
                if ints:
                    fact = f"({fact} or h(self.{ints[0][0]}) > other.{ints[0][0]})"
            body.append(f"    fact: {fact}")
            chosen = r.sample(targets, k=min(len(targets), r.randint(1, 3)))
            body.append(f"    attacks {', '.join(chosen)}")
            cost = f" cost {r.randint(0, 6)}" if r.random() < 0.6 else ""
            lines.append(f'argument {name} "claim {k}"{cost} {{')
            lines += body
            lines.append("}")
            arguments.append(name)
        agents = []
        for k in range(r.randint(2, 3)):
            values = []
            for name, kind, domain in self.features:
                if kind == "int":
                    values.append(f"{name} = {r.randint(*domain)}")
                elif kind == "bool":
                    values.append(f"{name} = {r.choice(['true', 'false'])}")
                else:
                    values.append(f"{name} = {r.choice(domain)}")
            budget = f" budget {r.randint(0, 20)}" if r.random() < 0.3 else ""
            lines.append(f"agent g{k}{budget} {{ {', '.join(values)} }}")
            agents.append(f"g{k}")
        return "\n".join(lines) + "\n", agents


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    return p.returncode, p.stdout, p.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("culture")
    ap.add_argument("--count", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    accepted = rejected = plays = 0
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for index in range(args.count):
            rng = random.Random(args.seed * 1_000_003 + index)
            text, agents = Gen(rng).culture(index)
            source = Path(tmp) / f"c{index}.culture"
            binary = Path(tmp) / f"c{index}.cbin"
            source.write_text(text)
            # build checks first: exit 0 is exactly "check accepts it" (and writes the .cbin).
            code, _, err = run([args.culture, "build", str(source), "-o", str(binary)])
            if code not in (0, 1) or "internal error" in err:
                failures.append(f"case {index}: build exited {code}: {err[:300]}")
                continue
            if code != 0:
                rejected += 1
                continue
            accepted += 1
            pro, opp = rng.sample(agents, 2)
            tail = ["--pro", pro, "--opp", opp, "--strategy", rng.choice(STRATEGIES),
                    "--seed", str(rng.randint(0, 1000))]
            if rng.random() < 0.3:
                tail.append("--json")
            from_source = run([args.culture, "play", str(source)] + tail)
            from_binary = run([args.culture, "play", str(binary)] + tail)
            plays += 1
            # stdout and status must agree; stderr differs by design (only a compilation warns).
            if from_source[:2] != from_binary[:2] or from_binary[2]:
                failures.append(f"case {index} (seed {args.seed}) {' '.join(tail)}:\n"
                                f"--- source\n{from_source}\n--- .cbin\n{from_binary}\n"
                                f"--- culture\n{text}")
    for f in failures[:5]:
        print("FAIL", f)
    print(f"{accepted} accepted ({plays} dialogues played from source and .cbin), {rejected} "
          f"rejected, {len(failures)} failures")
    # The generator must exercise the property: most cultures compile.
    if accepted < args.count // 2:
        print("FAIL: the generator produced too few valid cultures")
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
