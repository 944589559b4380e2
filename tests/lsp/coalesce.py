#!/usr/bin/env python3
"""A burst of full-text edits of a large document is analysed once, for its last text.

The session: didOpen of a 1 MB culture (examples/seat.culture and 1 MB of comments), 20
didChange notifications with the whole text, each giving Belle's opening argument another
sentence, then a hover on that argument. Checked: the hover shows the last edit's sentence; the
server published the document's diagnostics twice (after the open, and once for the burst, with
the last version), not once per edit.

The session is fed from a file, so that every message is waiting from the start and the result
does not depend on timing. `--measure` instead writes the same session through a pipe, as an
editor does, and prints how long the server took from the last edit to the hover's answer (a
measurement, not a check).

  coalesce.py --culture build/culture [--measure]
"""
import argparse
import json
import pathlib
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


def measure(binary):
    versions, seat = texts()
    head, edits, hover, tail = session(versions, seat)
    p = subprocess.Popen([binary, "lsp"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                         stderr=subprocess.DEVNULL)
    p.stdin.write(b"".join(frame(m) for m in head))
    p.stdin.flush()
    out = b""
    while b'publishDiagnostics' not in out:  # the open is analysed
        out += p.stdout.read1(1 << 20)
    burst = b"".join(frame(m) for m in edits)
    start = time.monotonic()
    p.stdin.write(burst + frame(hover))
    p.stdin.flush()
    while b'"id":2' not in out:
        out += p.stdout.read1(1 << 20)
    elapsed = time.monotonic() - start
    p.stdin.write(b"".join(frame(m) for m in tail))
    p.stdin.close()
    out += p.stdout.read()
    p.wait()
    analyses = sum(1 for m in unframe(out) if m.get("method") == "textDocument/publishDiagnostics")
    print(f"{EDITS} edits of {len(versions[-1].encode()) / 1e6:.2f} MB then a hover, through a "
          f"pipe: answered {elapsed * 1000:.0f} ms after the burst was sent; {analyses} analyses "
          f"published in all")
    return 0


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--culture", required=True)
    ap.add_argument("--measure", action="store_true")
    a = ap.parse_args()
    sys.exit(measure(a.culture) if a.measure else check(a.culture))
