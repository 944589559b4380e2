#!/usr/bin/env python3
"""A burst of full-text edits of a large document is analysed once, for its last text.

The session: didOpen of a 1 MB culture (examples/seat.culture and 1 MB of comments), 20
didChange notifications with the whole text, each giving Belle's opening argument another
sentence, then a hover on that argument. Checked: the hover shows the last edit's sentence; the
server published the document's diagnostics twice (after the open, and once for the burst, with
the last version), not once per edit.

The session is fed from a file, so that every message is waiting from the start and the result
does not depend on timing. `--measure` instead writes the same session through a pipe, as an
editor does, `--repeats` times, and prints from the burst's first byte to the hover's answer the
wall time, the server's own CPU time and the time it was runnable but waiting for a CPU (the
machine's load), each run and their medians (a measurement, not a check). The CPU and waiting
times are the kernel's per-thread counters (/proc/PID/task/*/schedstat, nanoseconds).

  coalesce.py --culture build/culture [--measure [--repeats N]]
"""
import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
EDITS = 20
URI = "file:///tmp/coalesce/seat_big.culture"


def frame(message):
    body = json.dumps(message).encode("utf-8")
    return b"Content-Length: %d\r\n\r\n" % len(body) + body


def unframe(out):
    messages = []
    while out:
        head, sep, rest = out.partition(b"\r\n\r\n")
        if not sep or not head.startswith(b"Content-Length: "):
            raise SystemExit(f"bad frame header: {out[:60]!r}")
        length = int(head[len(b"Content-Length: "):])
        messages.append(json.loads(rest[:length].decode("utf-8")))
        out = rest[length:]
    return messages


def texts():
    seat = (ROOT / "examples" / "seat.culture").read_text(encoding="utf-8")
    padding = "".join(f"// padding line {i:07d} of a large document, to reach a megabyte\n"
                      for i in range(16000))
    needle = '"I am older than you.'
    if needle not in seat:
        raise SystemExit(f"examples/seat.culture no longer holds {needle}")
    versions = [seat + padding]
    for i in range(1, EDITS + 1):
        versions.append(seat.replace(needle, f'"I am older than you, edit {i}.') + padding)
    return versions, seat


def session(versions, seat):
    # The hover lands on the name of the argument whose sentence the edits change.
    name_line = next(i for i, l in enumerate(seat.splitlines()) if "I am older than you" in l)
    head = [
        {"jsonrpc": "2.0", "id": 1, "method": "initialize", "params": {"capabilities": {}}},
        {"jsonrpc": "2.0", "method": "initialized", "params": {}},
        {"jsonrpc": "2.0", "method": "textDocument/didOpen",
         "params": {"textDocument": {"uri": URI, "languageId": "culture", "version": 0,
                                     "text": versions[0]}}},
    ]
    edits = [{"jsonrpc": "2.0", "method": "textDocument/didChange",
              "params": {"textDocument": {"uri": URI, "version": i},
                         "contentChanges": [{"text": versions[i]}]}}
             for i in range(1, len(versions))]
    column = seat.splitlines()[name_line].find("Older") + 2  # on the argument's name
    hover = {"jsonrpc": "2.0", "id": 2, "method": "textDocument/hover",
             "params": {"textDocument": {"uri": URI},
                        "position": {"line": name_line, "character": column}}}
    tail = [{"jsonrpc": "2.0", "id": 3, "method": "shutdown"},
            {"jsonrpc": "2.0", "method": "exit"}]
    return head, edits, hover, tail


def check(binary):
    versions, seat = texts()
    assert len(versions[-1].encode()) > 1_000_000, "the document should be over 1 MB"
    head, edits, hover, tail = session(versions, seat)
    with tempfile.TemporaryFile() as f:
        f.write(b"".join(frame(m) for m in head + edits + [hover] + tail))
        f.seek(0)
        p = subprocess.run([binary, "lsp"], stdin=f, capture_output=True, timeout=300)
    if p.returncode != 0:
        raise SystemExit(f"culture lsp exited {p.returncode}: {p.stderr.decode()[:500]}")
    messages = unframe(p.stdout)
    published = [m["params"] for m in messages
                 if m.get("method") == "textDocument/publishDiagnostics"
                 and m["params"]["uri"] == URI]
    answer = next(m for m in messages if m.get("id") == 2)
    hover_text = json.dumps(answer.get("result"))
    failures = []
    if f"edit {EDITS}" not in hover_text:
        failures.append(f"the hover does not show the last edit's sentence: {hover_text[:300]}")
    for i in range(1, EDITS):
        if f"edit {i}." in hover_text:
            failures.append(f"the hover shows edit {i}")
    versions_published = [d.get("version") for d in published]
    if versions_published != [0, EDITS]:
        failures.append(f"diagnostics were published for versions {versions_published}, "
                        f"expected [0, {EDITS}]: one analysis after the open, one for the burst")
    if any(d["diagnostics"] for d in published):
        failures.append(f"unexpected diagnostics: {published[-1]['diagnostics'][:2]}")
    for f in failures:
        print("FAIL:", f)
    if not failures:
        print(f"ok: {EDITS} edits of a {len(versions[-1].encode()) / 1e6:.2f} MB document, "
              f"{len(published)} analyses published, the hover shows the last edit")
    return 1 if failures else 0


def schedstat(pid):
    """(seconds on a CPU, seconds runnable but waiting) of every thread of process `pid`."""
    run = wait = 0
    for task in os.listdir(f"/proc/{pid}/task"):
        try:
            with open(f"/proc/{pid}/task/{task}/schedstat") as f:
                fields = f.read().split()
        except FileNotFoundError:  # a thread that ended meanwhile
            continue
        run += int(fields[0])
        wait += int(fields[1])
    return run / 1e9, wait / 1e9


def measure_once(binary, head, edits, hover, tail):
    p = subprocess.Popen([binary, "lsp"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                         stderr=subprocess.DEVNULL)
    p.stdin.write(b"".join(frame(m) for m in head))
    p.stdin.flush()
    out = b""
    while b'publishDiagnostics' not in out:  # the open is analysed
        out += p.stdout.read1(1 << 20)
    burst = b"".join(frame(m) for m in edits) + frame(hover)
    cpu0, wait0 = schedstat(p.pid)
    start = time.monotonic()
    p.stdin.write(burst)
    p.stdin.flush()
    while b'"id":2' not in out:
        out += p.stdout.read1(1 << 20)
    elapsed = time.monotonic() - start
    cpu1, wait1 = schedstat(p.pid)
    p.stdin.write(b"".join(frame(m) for m in tail))
    p.stdin.close()
    out += p.stdout.read()
    p.wait()
    analyses = sum(1 for m in unframe(out) if m.get("method") == "textDocument/publishDiagnostics")
    return elapsed, cpu1 - cpu0, wait1 - wait0, analyses


def measure(binary, repeats):
    versions, seat = texts()
    head, edits, hover, tail = session(versions, seat)
    runs = []
    for _ in range(repeats):
        elapsed, cpu, wait, analyses = measure_once(binary, head, edits, hover, tail)
        runs.append((elapsed, cpu, wait))
        print(f"  wall {elapsed * 1000:.0f} ms, server CPU {cpu * 1000:.0f} ms, server waiting "
              f"for a CPU {wait * 1000:.0f} ms; {analyses} analyses published")
    med = [statistics.median(r[i] for r in runs) for i in range(3)]
    print(f"{EDITS} edits of {len(versions[-1].encode()) / 1e6:.2f} MB then a hover, through a "
          f"pipe, {repeats} runs, medians: wall {med[0] * 1000:.0f} ms from the burst to the "
          f"answer, server CPU {med[1] * 1000:.0f} ms, server waiting for a CPU "
          f"{med[2] * 1000:.0f} ms (load {os.getloadavg()[0]:.1f})")
    return 0


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--culture", required=True)
    ap.add_argument("--measure", action="store_true")
    ap.add_argument("--repeats", type=int, default=9)
    a = ap.parse_args()
    sys.exit(measure(a.culture, a.repeats) if a.measure else check(a.culture))
