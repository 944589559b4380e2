#!/usr/bin/env python3
"""Every example through `culture lsp` in one session: no diagnostics for any, and the outline
of each lists as many motions and arguments as `culture check` counts.

  examples.py --culture build/culture
"""
import argparse
import json
import pathlib
import re
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from golden import ROOT, frame, unframe  # noqa: E402

MOTION, ARGUMENT = 24, 5  # the LSP SymbolKinds the server gives motions and arguments


def message(**fields):
    return frame(json.dumps({"jsonrpc": "2.0", **fields}).encode())


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--culture", required=True)
    binary = str(pathlib.Path(ap.parse_args().culture).resolve())
    examples = sorted((ROOT / "examples").glob("*.culture"))
    expected = {}
    for path in examples:
        out = subprocess.run([binary, "check", str(path)], capture_output=True, text=True)
        counted = re.search(r"(\d+) arguments?", out.stdout)
        if out.returncode != 0 or counted is None:
            print(f"culture check {path.name} failed:\n{out.stdout}{out.stderr}")
            return 1
        expected[path.as_uri()] = int(counted.group(1))
    data = message(id=0, method="initialize", params={"capabilities": {"textDocument": {
        "documentSymbol": {"hierarchicalDocumentSymbolSupport": True}}}})
    for n, path in enumerate(examples, 1):
        data += message(method="textDocument/didOpen", params={"textDocument": {
            "uri": path.as_uri(), "languageId": "culture", "version": 1,
            "text": path.read_text(encoding="utf-8")}})
        data += message(id=n, method="textDocument/documentSymbol",
                        params={"textDocument": {"uri": path.as_uri()}})
    data += message(id=len(examples) + 1, method="shutdown") + message(method="exit")
    p = subprocess.run([binary, "lsp"], input=data, capture_output=True, timeout=60)
    failures = []
    if p.returncode != 0:
        failures.append(f"exit status {p.returncode}: {p.stderr.decode()}")
    published, outlines = {}, {}
    for m in unframe(p.stdout):
        if m.get("method") == "textDocument/publishDiagnostics":
            published[m["params"]["uri"]] = m["params"]["diagnostics"]
        elif isinstance(m.get("id"), int) and 1 <= m["id"] <= len(examples):
            outlines[examples[m["id"] - 1].as_uri()] = m.get("result") or []
    for uri, count in expected.items():
        name = uri.rsplit("/", 1)[1]
        if published.get(uri) != []:
            failures.append(f"{name}: diagnostics {published.get(uri)}")
        got = sum(1 for s in outlines.get(uri, []) if s["kind"] in (MOTION, ARGUMENT))
        if got != count:
            failures.append(f"{name}: the outline has {got} motions and arguments, check says {count}")
    for f in failures:
        print("FAIL", f)
    print(f"{len(examples)} examples, {len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
