#!/usr/bin/env python3
"""`culture serve`: a scripted exchange, then hostile input; one answer per request, always.

  serve.py CULTURE EXAMPLES_DIR

The exchange compiles seat.culture and checks play, omega, table and solve against the
one-shot commands (`culture play --json`, `culture solve`). The hostile part sends lines that
are not JSON, not objects, of wrong types, out of range, deeply nested, over the size bound and
random bytes, and checks that each gets an error object, that the server stays alive and keeps
its culture, and that it exits 0 at the end of input.
"""

import json
import pathlib
import random
import subprocess
import sys


def fail(message):
    print(f"serve: FAIL: {message}")
    sys.exit(1)


def exchange(culture, lines, timeout=120):
    data = b"".join(l if isinstance(l, bytes) else (l + "\n").encode() for l in lines)
    p = subprocess.run([culture, "serve"], input=data, capture_output=True, timeout=timeout)
    if p.returncode != 0:
        fail(f"serve exited {p.returncode}: {p.stderr.decode(errors='replace')[:500]}")
    answers = [json.loads(line) for line in p.stdout.decode().splitlines()]
    return answers


def check_audit(culture, examples):
    """The audit op: chunks add up to the whole; every dialogue is decided by one argument (or
    its opening was unaffordable); none is conceded without budgets; a conceded dialogue has a
    reason the loser could not afford."""
    boat = str(pathlib.Path(examples) / "boat.culture")
    base = {"op": "audit", "pairs": 24, "budgets": 8, "strategies": ["defensive", "min_cost"],
            "seed": 5}
    whole, first, second = exchange(culture, [
        json.dumps({"op": "compile", "file": boat}), json.dumps(base),
        json.dumps({**base, "from": 0, "to": 10}), json.dumps({**base, "from": 10})])[1:]
    for part in (whole, first, second):
        if not part.get("ok"):
            fail(f"audit: {part}")
    motion = [a["name"] for a in whole["arguments"]].index("RightOfWay")
    for s, (w, a, b) in enumerate(zip(whole["strategies"], first["strategies"],
                                      second["strategies"])):
        added = [x + y for x, y in zip(a["conceded"], b["conceded"])]
        if added != w["conceded"]:
            fail(f"audit: chunks' conceded {added} != the whole's {w['conceded']}")
        for i, (wa, aa, ba) in enumerate(zip(w["arguments"], a["arguments"], b["arguments"])):
            for key in ("unaffordable", "decided"):
                if [x + y for x, y in zip(aa[key], ba[key])] != wa[key]:
                    fail(f"audit: chunks of {key} of argument {i} do not add up")
        rows = len(w["conceded"])
        if rows != base["budgets"] + 2 or w["conceded"][-1] != 0:
            fail(f"audit {w['strategy']}: conceded {w['conceded']} (rows 0..G then unlimited; "
                 f"none conceded without budgets)")
        for row in range(rows):
            decided = sum(x["decided"][row] for x in w["arguments"])
            unopened = base["pairs"] - decided
            if unopened < 0 or unopened > w["arguments"][motion]["unaffordable"][row]:
                fail(f"audit {w['strategy']} row {row}: {decided} decided of {base['pairs']}")
            reasons = sum(x["unaffordable"][row] for x in w["arguments"])
            if w["conceded"][row] and not reasons:
                fail(f"audit {w['strategy']} row {row}: conceded without a reason")
    if sum(w["conceded"][0] for w in whole["strategies"]) == 0:
        fail("audit: nothing conceded at budget 0 on boat.culture (the audit measured nothing)")


def check_completion(culture, seat):
    """The complete op answers the language server's completion on the last check's text."""
    text = pathlib.Path(seat).read_text().replace("fact: higher(health)", "fact: self.")
    line = next(i for i, l in enumerate(text.split("\n")) if "fact: self." in l)
    character = text.split("\n")[line].index("self.") + len("self.")
    [before] = exchange(culture, [json.dumps({"op": "complete", "line": 0, "character": 0})])
    member, general = exchange(culture, [
        json.dumps({"op": "check", "source": text, "name": "seat.culture"}),
        json.dumps({"op": "complete", "line": line, "character": character}),
        json.dumps({"op": "complete", "line": 0, "character": 0})])[1:]
    if before != {"id": None, "ok": True, "completion": None}:
        fail(f"complete before any check: {before}")
    labels = lambda a: {i["label"] for i in a["completion"]["items"]}
    if labels(member) != {"age", "health"}:
        fail(f"complete after `self.`: {labels(member)}")
    for want in ("phrase", "feature", "Older", "higher", "healthy", "ranked"):
        if want not in labels(general):
            fail(f"complete: `{want}` not offered at the start of the file: {sorted(labels(general))}")
    # A template of a module seat does not import comes with the import it needs, placed after
    # seat's own `import std.compare`.
    ranked = next(i for i in general["completion"]["items"] if i["label"] == "ranked")
    import_line = text.split("\n").index("import std.compare")
    edit = {"newText": "import std.priority\n",
            "range": {"start": {"line": import_line + 1, "character": 0},
                      "end": {"line": import_line + 1, "character": 0}}}
    if ranked.get("additionalTextEdits") != [edit] or "std.priority" not in ranked["detail"]:
        fail(f"complete: the unimported template `ranked`: {ranked}")
    # Go to definition of `higher` (seat's `fact: higher(age)`): std.compare's file, at its def.
    use = next(i for i, l in enumerate(text.split("\n")) if "fact: higher(age)" in l)
    _, where = exchange(culture, [
        json.dumps({"op": "check", "source": text, "name": "seat.culture"}),
        json.dumps({"op": "definition", "line": use,
                    "character": text.split("\n")[use].index("higher") + 1})])
    target = where.get("definition") or {}
    module = pathlib.Path(seat).parents[1] / "stdlib" / "std" / "compare.culture"
    def_line = next(i for i, l in enumerate(module.read_text().split("\n")) if l.startswith("def higher"))
    if not target.get("uri", "").endswith("/stdlib/std/compare.culture") or \
            target["range"]["start"] != {"line": def_line, "character": 4}:
        fail(f"definition of higher: {where} (want std/compare.culture line {def_line + 1})")
    higher = next(i for i in general["completion"]["items"] if i["label"] == "higher")
    if "additionalTextEdits" in higher:
        fail(f"complete: `higher` is imported already, yet brings an import: {higher}")


def main():
    culture, examples = sys.argv[1], sys.argv[2]
    seat = f"{examples}/seat.culture"
    requests = [
        {"id": 1, "op": "compile", "file": seat},
        {"id": 2, "op": "play", "pro": "belle", "opp": "cadence", "budget": 10,
         "transcript": True},
        {"id": "three", "op": "omega", "pro": "belle", "opp": "cadence"},
        {"id": 4, "op": "table", "budget": 10},
        {"id": 5, "op": "solve", "task": "DS-PR", "arguments": 3, "attacks": [[1, 2], [2, 3]],
         "argument": 3},
        {"id": 6, "op": "solve", "task": "SE-GR", "arguments": 3, "attacks": [[1, 2], [2, 3]]},
        {"id": 7, "op": "play", "pro": "belle", "opp": "cadence", "strategy": "mincost"},
        {"id": 8, "op": "compile", "source": "culture broken {", "name": "x.culture"},
        {"id": 9, "op": "omega", "pro": "belle", "opp": "cadence"},  # still seat
    ]
    answers = exchange(culture, [json.dumps(r) for r in requests])
    if [a["id"] for a in answers] != [r["id"] for r in requests]:
        fail(f"the answers' ids {[a['id'] for a in answers]} do not follow the requests")
    by_id = {a["id"]: a for a in answers}
    if not by_id[1]["ok"] or by_id[1]["culture"] != "seat" or "belle" not in by_id[1]["agents"]:
        fail(f"compile: {by_id[1]}")
    one_shot = json.loads(subprocess.run(
        [culture, "play", seat, "--pro", "belle", "--opp", "cadence", "--budget", "10", "--json"],
        capture_output=True, text=True, check=True).stdout)
    if by_id[2]["transcript"] != one_shot:
        fail("play: the transcript differs from `culture play --json`")
    if by_id["three"]["omega"] not in ("pro", "opp") or by_id[9] != {**by_id["three"], "id": 9}:
        fail(f"omega: {by_id['three']} / after a failed compile {by_id[9]}")
    rows = by_id[4]["rows"]
    agents = by_id[1]["agents"]
    if len(rows) != len(agents) * (len(agents) - 1):
        fail(f"table: {len(rows)} rows for {len(agents)} agents")
    row = next(r for r in rows if r["pro"] == "belle" and r["opp"] == "cadence")
    if row["winner"] != by_id[2]["winner"] or row["omega"] != by_id["three"]["omega"]:
        fail(f"table: belle vs cadence {row} disagrees with play and omega")
    # The witness of every row, and of omega, is the one `culture table --json` names.
    one_table = json.loads(subprocess.run([culture, "table", seat, "--json"], capture_output=True,
                                          text=True, check=True).stdout)
    want = {(r["pro"], r["opp"]): (r["by"], r["by_node"]) for r in one_table["pairs"]}
    for r in rows:
        if (r["by"], r["by_node"]) != want[(r["pro"], r["opp"])]:
            fail(f"table: {r['pro']} vs {r['opp']} decided by {r['by']} ({r['by_node']}), "
                 f"`culture table` says {want[(r['pro'], r['opp'])]}")
    if (by_id["three"]["by"], by_id["three"]["by_node"]) != want[("belle", "cadence")]:
        fail(f"omega: witness {by_id['three']} differs from `culture table`'s")
    if by_id[5] != {"id": 5, "ok": True, "accepted": True}:
        fail(f"solve DS-PR: {by_id[5]}")
    if by_id[6]["extension"] != [1, 3]:
        fail(f"solve SE-GR: {by_id[6]}")
    if by_id[7]["ok"] or by_id[7]["error"]["code"] != "strategy" or \
            "did you mean `min_cost`" not in by_id[7]["error"]["message"]:
        fail(f"unknown strategy: {by_id[7]}")
    if by_id[8]["ok"] or by_id[8]["error"]["code"] != "compile" or \
            "x.culture" not in by_id[8]["error"]["message"]:
        fail(f"broken source: {by_id[8]}")

    check_audit(culture, examples)
    check_completion(culture, seat)

    # Hostile input: every line is answered with an error, and the culture stays loaded.
    rng = random.Random(20)
    hostile = [
        "", "not json", "[1, 2]", "null", "\"op\"", "{}", '{"op": 7}', '{"op": "dance"}',
        '{"op": "play"}', '{"op": "play", "pro": 1, "opp": "cadence"}',
        '{"op": "play", "pro": "belle", "opp": "cadence", "budget": -1}',
        '{"op": "play", "pro": "belle", "opp": "cadence", "budget": 1e300}',
        '{"op": "play", "pro": "belle", "opp": "cadence", "seed": "x"}',
        '{"op": "play", "pro": "belle", "opp": "cadence", "motion": "Nope"}',
        '{"op": "play", "pro": "belle:age=999999999999", "opp": "cadence"}',
        '{"op": "compile"}', '{"op": "compile", "file": "/nonexistent/x.culture"}',
        '{"op": "compile", "file": "/dev/null", "source": "x"}',
        '{"op": "solve", "task": "XX-PR", "arguments": 2, "attacks": []}',
        '{"op": "solve", "task": "DS-PR", "arguments": 0, "attacks": []}',
        '{"op": "solve", "task": "DS-PR", "arguments": 99999999999, "attacks": []}',
        '{"op": "solve", "task": "DS-PR", "arguments": 2, "attacks": [[0, 1]], "argument": 1}',
        '{"op": "solve", "task": "DS-PR", "arguments": 2, "attacks": [[1, 3]], "argument": 1}',
        '{"op": "solve", "task": "DS-PR", "arguments": 2, "attacks": [[1]], "argument": 1}',
        '{"op": "solve", "task": "DS-PR", "arguments": 2, "attacks": [], "argument": 5}',
        "[" * 100000 + "]" * 100000,
        '{"op": "' + "x" * (5 << 20) + '"}',  # over the 4 MiB line bound
        '{"op": "omega", "pro": "belle", "opp": "cadence", "id": {"nested": [1, 2]}}',
    ]
    for _ in range(200):
        hostile.append(bytes(rng.randrange(256) for _ in range(rng.randrange(1, 80)))
                       .replace(b"\n", b" ") + b"\n")
    answers = exchange(culture, [json.dumps(requests[0])] + hostile)
    if len(answers) != 1 + len(hostile):
        fail(f"{len(answers)} answers for {1 + len(hostile)} lines")
    good = {"omega"}
    for line, answer in zip(hostile, answers[1:]):
        shown = (line if isinstance(line, str) else line.decode(errors="replace"))[:60]
        if answer.get("omega") in ("pro", "opp"):
            continue  # the one valid request in the list
        if answer.get("ok") is not False or not answer["error"]["message"]:
            fail(f"hostile line {shown!r} got {str(answer)[:200]}")
    if answers[-201]["omega"] != by_id["three"]["omega"] or answers[-201]["id"] != {"nested": [1, 2]}:
        fail(f"the culture or the id was lost among hostile lines: {answers[-201]}")
    del good
    # A quit ends the session; nothing after it is read.
    answers = exchange(culture, ['{"op": "quit", "id": 1}', '{"op": "omega"}'])
    if answers != [{"id": 1, "ok": True}]:
        fail(f"quit: {answers}")
    print(f"serve: {len(requests)} scripted requests and {len(hostile)} hostile lines answered")


if __name__ == "__main__":
    main()
