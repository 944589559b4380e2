#!/usr/bin/env python3
"""Checks the numbers of a report's headline against the store, computed here independently
from `culture export-results` CSV (tests/study/headline.sh runs it).

  headline_check.py culture CULTURE_BIN STUDY_DIR CULTURE_FILE [CUT_STUDY_DIR [SAMPLE_DIR]]
      every headline of STUDY_DIR/report/summary.md: the argument named is the one with the
      largest share of dialogues as an unaffordable reason over the finite budgets, its cost
      is the culture's ("cost 4 / 7 (hypothesis / fact)" when its forms differ), and every
      share and budget it quotes is the store's. With CUT_STUDY_DIR (the same study of a copy
      of the culture whose named argument costs what the headline's cut says), the measured
      counterfactual's numbers are that study's, and its "instead of" numbers this one's (or,
      for a study replayed on a sample, SAMPLE_DIR's: the same study of the sample's agents);
      "(unchanged)" stands for an equal number, never "instead of" it. The cut is shown at the
      peak, or at the first budget affording a form it makes cheaper when the peak affords none
      (a g = 0 peak), or said to change nothing when no budget studied affords one.
      Prints the strategy, argument and cut cost ("1", or "1/3" for hypothesis/fact) of the
      first headline (for the shell to build the copy).
  headline_check.py tournament CULTURE_BIN STUDY_DIR
      the takeaway line: the opponent's best reply and the l_SL ranges, from the matches table.
"""
import collections
import csv
import io
import json
import re
import subprocess
import sys


def fail(message):
    print(f"headline_check: {message}", file=sys.stderr)
    sys.exit(1)


def table(culture, study, name):
    text = subprocess.run([culture, "export-results", study, "--table", name, "--csv", "-"],
                          check=True, capture_output=True, text=True).stdout
    return list(csv.DictReader(io.StringIO(text)))


def pct(part, whole):
    return "{:.1f}%".format(100.0 * part / whole if whole > 0 else 0.0)


class Audit:
    """The store's budgets and audit tables summed over trials."""

    def __init__(self, culture, study):
        self.dialogues = collections.Counter()  # (strategy, budget)
        self.conceded = collections.Counter()
        self.unaffordable = collections.Counter()  # (strategy, budget, argument index)
        self.decided = collections.Counter()
        for r in table(culture, study, "budgets"):
            key = (r["strategy"], budget(r["budget"]))
            self.dialogues[key] += int(r["dialogues"])
            self.conceded[key] += int(r["conceded"])
        for r in table(culture, study, "audit"):
            key = (r["strategy"], budget(r["budget"]), int(r["argument"]))
            self.unaffordable[key] += int(r["unaffordable"])
            self.decided[key] += int(r["decided"])
        self.budgets = sorted({b for (_, b) in self.dialogues if b >= 0})

    def sweep(self, strategy, argument):
        u = sum(self.unaffordable[(strategy, b, argument)] for b in self.budgets)
        d = sum(self.dialogues[(strategy, b)] for b in self.budgets)
        return u, d

    def peak(self, strategy, argument):
        best, at = -1.0, None
        for b in self.budgets:
            d = self.dialogues[(strategy, b)]
            v = self.unaffordable[(strategy, b, argument)] / d if d else 0.0
            if v > best:
                best, at = v, b
        return at

    def under_1pct_from(self, strategy):
        start = None
        for b in reversed(self.budgets):
            if self.conceded[(strategy, b)] / self.dialogues[(strategy, b)] >= 0.01:
                break
            start = b
        if start is None:
            return "no budget studied"
        return "every budget studied" if start == self.budgets[0] else f"g = {start}"


def budget(text):
    return -1 if text == "unlimited" else int(text)


# The cost: "cost 7", or "cost 4 / 7 (hypothesis / fact)" for an argument whose forms differ.
HEADLINE = re.compile(
    r"^- \*\*Under (\S+) play\*\*, `(\w+)` \((cost \d+(?: / \d+ \(hypothesis / fact\))?)\) "
    r"is the reason the loser could not afford in ([\d.]+%) of the dialogues over budgets "
    r"(\d+)\.\.(\d+), more than any other argument, and in ([\d.]+%) at g = (\d+) \(it decides "
    r"([\d.]+%) of the dialogues at unlimited budget\); the loss \(l_SL\) is under 1% from "
    r"([^(]+) \(([\d.]+%) at g = (\d+)\)\.(.*)$")
# "(instead of X)" names what a number was before the cut; "(unchanged)" when it was the same.
WAS = r" \((?:instead of (.+?)|unchanged)\)"
CUT = re.compile(
    r"^ Cutting its cost to (\d+(?: / \d+)?) would make it that reason in ([\d.]+%) of the "
    r"dialogues over budgets \d+\.\.\d+" + WAS + r" and in ([\d.]+%) at g = (\d+)" + WAS +
    r"; the loss would be ([\d.]+%) at g = (\d+)" + WAS + r" and under 1% from (.+?)" + WAS +
    r"\.(?: At its peak, g = (\d+), the cut changes nothing \(the forms it makes cheaper are "
    r"still unaffordable there\); g = (\d+) is the smallest budget studied that affords one of "
    r"them\.)? Measured: (every dialogue of the study \(\d+ per budget\)|the \d+ dialogues per "
    r"budget among the study's first (\d+) agents of trial 0) replayed")
# No budget studied affords a form the cut makes cheaper: nothing measured.
NOTHING = re.compile(
    r"^ Cutting its cost to (\d+(?: / \d+)?) would change nothing the study can show: every "
    r"budget studied is below (\d+) \(the largest is g = (\d+)\), so the forms it makes cheaper "
    r"are still unaffordable at all of them\.$")


def expect(what, shown, computed):
    if shown != computed:
        fail(f"{what}: summary.md says {shown}, the store gives {computed}")


def expect_cut(what, shown, audit, strategy, g, arg):
    """A counterfactual's four numbers (sweep share, share at g, loss at g, loss threshold)."""
    computed = [pct(*audit.sweep(strategy, arg)),
                pct(audit.unaffordable[(strategy, g, arg)], audit.dialogues[(strategy, g)]),
                pct(audit.conceded[(strategy, g)], audit.dialogues[(strategy, g)]),
                audit.under_1pct_from(strategy)]
    for label, a, b in zip(("sweep", "at g", "loss at g", "threshold"), shown, computed):
        expect(f"{what}, {label}", a, b)


def costs(argument):
    """An argument's (hypothesis, fact) costs from `culture export --format json` (a motion has
    no fact form there: its one cost is both)."""
    hypothesis = argument.get("hypothesis_cost", 0)
    return hypothesis, argument.get("fact_cost", hypothesis)


def cost_text(argument):
    """The cost as the headline says it: "cost 7", or "cost 4 / 7 (hypothesis / fact)" when the
    forms differ (report_culture.cpp's cost_text)."""
    h, f = costs(argument)
    return f"cost {f}" if h == f else f"cost {h} / {f} (hypothesis / fact)"


def the_cut(argument):
    """What the headline's cut is: its text ("1" or "1 / 3") and the new cost of the cheapest
    form it changes (below that no form it changes is affordable, cut or not), or None."""
    hypothesis, fact = costs(argument)
    h, f = hypothesis // 2, fact // 2
    changed = [h] if h < hypothesis else []
    changed += [f] if not argument["motion"] and f < fact else []
    return (str(h) if h == f else f"{h} / {f}"), min(changed) if changed else None


def measured_at(budgets, peak, cheapest):
    """The budget the cut is measured at: the peak if it affords the cheapest changed form, else
    the first budget that does (None when none does)."""
    if peak >= cheapest:
        return peak
    return next((b for b in budgets if b >= cheapest), None)


def before_and_after(c, groups):
    """The four (after, before) pairs of a cut sentence; "(unchanged)" means before == after,
    and "(instead of X)" must name another X."""
    pairs = []
    for after, before in groups:
        if before is not None and before == after:
            fail(f"the cut says {after} (instead of {before}): the same value as if it moved")
        pairs.append((after, after if before is None else before))
    return pairs


def check_culture(culture, study, culture_file, cut_study, sample_study):
    arguments = json.loads(subprocess.run(
        [culture, "export", culture_file, "--format", "json"], check=True, capture_output=True,
        text=True).stdout)["arguments"]
    names = [a["name"] for a in arguments]
    audit = Audit(culture, study)
    cut = Audit(culture, cut_study) if cut_study else None
    # A large study's cut is measured on a sample: its "instead of" numbers are those of the
    # study of the sample's agents alone (agent k is the same agent however many are drawn).
    before = Audit(culture, sample_study) if sample_study else audit
    with open(f"{study}/report/summary.md") as f:
        lines = [line.rstrip("\n") for line in f if line.startswith("- **Under ")]
    if not lines:
        fail("summary.md has no headline")
    first = None
    for line in lines:
        m = HEADLINE.match(line)
        if not m:
            fail(f"a headline not in the expected form: {line}")
        strategy, name = m.group(1), m.group(2)
        arg = names.index(name)
        if m.group(3) != cost_text(arguments[arg]):
            fail(f"{strategy}: summary.md says {name} has {m.group(3)}, the culture gives "
                 f"{cost_text(arguments[arg])}")
        # The argument named has the largest sweep share of all (first in declaration order).
        shares = [audit.sweep(strategy, a) for a in range(len(names))]
        values = [u / d for u, d in shares]
        expect(f"{strategy}: the top argument", name, names[values.index(max(values))])
        expect(f"{strategy}: its sweep share", m.group(4), pct(*shares[arg]))
        g = audit.peak(strategy, arg)
        expect(f"{strategy}: its peak budget", int(m.group(8)), g)
        expect(f"{strategy}: its peak share", m.group(7),
               pct(audit.unaffordable[(strategy, g, arg)], audit.dialogues[(strategy, g)]))
        expect(f"{strategy}: decided at unlimited", m.group(9),
               pct(audit.decided[(strategy, -1, arg)], audit.dialogues[(strategy, -1)]))
        expect(f"{strategy}: the loss threshold", m.group(10).strip(),
               audit.under_1pct_from(strategy))
        expect(f"{strategy}: the loss at the peak", m.group(11),
               pct(audit.conceded[(strategy, g)], audit.dialogues[(strategy, g)]))
        cost, cheapest = the_cut(arguments[arg])
        at = measured_at(audit.budgets, g, cheapest)
        if at is None:
            n = NOTHING.match(m.group(13))
            if not n:
                fail(f"{strategy}: no budget affords the cut, yet the headline says: "
                     f"{m.group(13)}")
            expect(f"{strategy}: the cut", n.group(1), cost)
            expect(f"{strategy}: the cheapest cut form", int(n.group(2)), cheapest)
            expect(f"{strategy}: the largest budget", int(n.group(3)), audit.budgets[-1])
            first = first or (strategy, name, cost.replace(" ", ""))
            continue
        c = CUT.match(m.group(13))
        if not c:
            fail(f"{strategy}: no measured counterfactual: {m.group(13)}")
        expect(f"{strategy}: the cut", c.group(1), cost)
        expect(f"{strategy}: the budget the cut is shown at", (int(c.group(5)), int(c.group(8))),
               (at, at))
        # Moved off the peak exactly when the peak affords no form the cut makes cheaper.
        moved = (int(c.group(12)), int(c.group(13))) if c.group(12) else None
        expect(f"{strategy}: the sentence moving the cut off the peak", moved,
               None if at == g else (g, at))
        if (c.group(15) is None) != (sample_study is None):
            fail(f"{strategy}: the cut's sample is not the one expected: {c.group(14)}")
        pairs = before_and_after(c, [(c.group(2), c.group(3)), (c.group(4), c.group(6)),
                                     (c.group(7), c.group(9)), (c.group(10), c.group(11))])
        # "instead of": the study as it is, replayed on the sample (or whole), is the store.
        expect_cut(f"{strategy}: before the cut", [b for _, b in pairs], before, strategy, at,
                   arg)
        first = first or (strategy, name, cost.replace(" ", ""))
        if cut is not None and name == first[1]:  # the edited culture's own study
            expect_cut(f"{strategy}: after the cut", [a for a, _ in pairs], cut, strategy, at,
                       arg)
    print(*first)


def check_tournament(culture, study):
    rates = collections.defaultdict(list)  # (metric, pro, opp) -> per-trial rates
    strategies = []
    for r in table(culture, study, "matches"):
        d = int(r["dialogues"])
        strategies += [s for s in (r["pro"],) if s not in strategies]
        rates[("wins", r["pro"], r["opp"])].append(int(r["pro_wins"]) / d)
        rates[("l_SL", r["pro"], r["opp"])].append(int(r["conceded"]) / d)
    mean = {k: sum(v) / len(v) for k, v in rates.items()}
    best = [min(strategies, key=lambda o, p=p: mean[("wins", p, o)]) for p in strategies]
    with open(f"{study}/report/summary.md") as f:
        text = f.read()
    m = re.search(r"^\*\*(.*)\*\*$", text, re.M)
    if not m:
        fail("tournament summary.md has no takeaway line")
    line = m.group(1)
    if len(set(best)) == 1:
        wins = [mean[("wins", p, best[0])] for p in strategies]
        span = "{:.2f}-{:.2f}".format(min(wins), max(wins))
        if min(wins) == max(wins):
            span = "{:.2f}".format(min(wins))
        want = (f"{best[0]} is the opponent's best reply to every proponent strategy (the "
                f"proponent wins {span} against it)")
        if not line.startswith(want):
            fail(f"takeaway: {line!r} does not start with {want!r}")
    else:
        for p, b in zip(strategies, best):
            if f"{b} to {p} (" not in line:
                fail(f"takeaway: {line!r} does not name {b} as the best reply to {p}")
    column = {o: sum(mean[("l_SL", p, o)] for p in strategies) for o in strategies}
    fairest = min(strategies, key=lambda o: column[o])
    worst = max(strategies, key=lambda o: column[o])

    def a(word):  # "an offensive one"
        return ("an " if word[0] in "aeiou" else "a ") + word

    if f"lowest facing {a(fairest)} opponent" not in line:
        fail(f"takeaway: {line!r} does not name {fairest} as the fairest opponent")
    if f"highest facing {a(worst)} one" not in line:
        fail(f"takeaway: {line!r} does not name {worst} as the least fair opponent")


def main():
    if len(sys.argv) >= 5 and sys.argv[1] == "culture":
        check_culture(sys.argv[2], sys.argv[3], sys.argv[4],
                      sys.argv[5] if len(sys.argv) > 5 and sys.argv[5] else None,
                      sys.argv[6] if len(sys.argv) > 6 and sys.argv[6] else None)
    elif len(sys.argv) == 4 and sys.argv[1] == "tournament":
        check_tournament(sys.argv[2], sys.argv[3])
    else:
        print(__doc__, file=sys.stderr)
        sys.exit(2)


if __name__ == "__main__":
    main()
