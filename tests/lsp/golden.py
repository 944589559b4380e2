#!/usr/bin/env python3
"""Golden transcripts of `culture lsp` sessions.

Each case is NAME.jsonl (the client's side) beside NAME.jsonl.out (the server's side). A case
holds one item per line (blank lines and `#` comments are ignored):
  {...}                 a JSON-RPC message, framed with Content-Length and sent
  RAW "json string"     bytes sent exactly as written (framing errors, bad headers)
  ARGS --opt value      extra arguments of `culture lsp` (first lines only)
  PAUSE                 the user pauses: the server publishes the diagnostics of the changes
                        before it (it coalesces consecutive didChange notifications otherwise);
                        sent as a request of an unknown method, whose answer is left out of the
                        expected output
Inside messages, strings may use $ROOT (the repository's absolute path), and three objects are
replaced before sending:
  {"$file": "examples/seat.culture", "replace": [["old", "new"], ...]}
      the text of a file of the repository, with each `old` replaced by `new` (first
      occurrence), for didOpen/didChange;
  {"$at": "self.|age", "in": "examples/seat.culture", "nth": 0, "replace": [...]}
      the LSP position (0-based line, UTF-16 character) of the `|` in the nth occurrence of
      the needle (without the bar) in that text;
  {"$big": N}           a string of N spaces (oversized messages).
The expected output lists every message the server wrote, as indented JSON with sorted keys,
file URIs and paths of the repository written $ROOT and the version $VERSION; then its stderr
after `--- stderr ---` (when there is any) and `--- exit N ---`. The server's framing is
checked strictly: a malformed frame fails the case.

  golden.py --culture build/culture DIR            check every case in the folder
  golden.py --culture build/culture DIR --update   rewrite the expectations (review the diff)
"""
import json
import pathlib
import shlex
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "support"))
import golden_cases  # noqa: E402

ROOT = golden_cases.ROOT


def file_text(spec):
    text = (ROOT / spec["$file" if "$file" in spec else "in"]).read_text(encoding="utf-8")
    for old, new in spec.get("replace", []):
        if old not in text:
            raise SystemExit(f"replace: `{old}` not in {spec}")
        text = text.replace(old, new, 1)
    return text


def position(spec):
    text = file_text(spec)
    needle = spec["$at"]
    if needle.count("|") != 1:
        raise SystemExit(f"$at needs one `|`: {needle}")
    bar = needle.index("|")
    plain = needle.replace("|", "")
    at = -1
    for _ in range(spec.get("nth", 0) + 1):
        at = text.find(plain, at + 1)
        if at < 0:
            raise SystemExit(f"$at: `{plain}` not found in {spec['in']}")
    offset = at + bar
    line = text.count("\n", 0, offset)
    start = text.rfind("\n", 0, offset) + 1
    # LSP columns are UTF-16 code units.
    character = len(text[start:offset].encode("utf-16-le")) // 2
    return {"line": line, "character": character}


def expand(value):
    if isinstance(value, dict):
        if "$file" in value:
            return file_text(value)
        if "$at" in value:
            return position(value)
        if "$big" in value:
            return " " * value["$big"]
        return {k: expand(v) for k, v in value.items()}
    if isinstance(value, list):
        return [expand(v) for v in value]
    if isinstance(value, str):
        return value.replace("$ROOT", str(ROOT))
    return value


def frame(body):
    return b"Content-Length: %d\r\n\r\n" % len(body) + body


PAUSE_ID = "golden-pause-"


def parse_case(case):
    args, data = [], b""
    pauses = 0
    for number, line in enumerate(case.read_text(encoding="utf-8").splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        if line == "PAUSE":
            pauses += 1
            pause = {"jsonrpc": "2.0", "id": f"{PAUSE_ID}{pauses}", "method": "$/golden/pause"}
            data += frame(json.dumps(pause).encode("utf-8"))
        elif line.startswith("ARGS "):
            args += shlex.split(line[5:])
        elif line.startswith("RAW "):
            data += json.loads(line[4:]).encode("utf-8")
        else:
            try:
                message = json.loads(line)
            except json.JSONDecodeError as e:
                raise SystemExit(f"{case}:{number}: {e}")
            data += frame(json.dumps(expand(message), ensure_ascii=False).encode("utf-8"))
    return args, data


def unframe(out):
    """The server's messages; raises ValueError on a malformed frame."""
    messages = []
    while out:
        head, sep, rest = out.partition(b"\r\n\r\n")
        if not sep or not head.startswith(b"Content-Length: "):
            raise ValueError(f"bad frame header: {out[:60]!r}")
        length = int(head[len(b"Content-Length: "):])
        if len(rest) < length:
            raise ValueError("frame shorter than its Content-Length")
        messages.append(json.loads(rest[:length].decode("utf-8")))
        out = rest[length:]
    return messages


def normalise(text):
    root = str(ROOT)
    return text.replace("file://" + root, "file://$ROOT").replace(root, "$ROOT")


def run(binary, case):
    args, data = parse_case(case)
    # The session is a file, not a pipe: every message is there from the start, so which
    # didChange notifications the server coalesces (all those before the next other message)
    # does not depend on timing.
    with tempfile.TemporaryFile() as session:
        session.write(data)
        session.seek(0)
        try:
            p = subprocess.run([binary, "lsp"] + args, cwd=ROOT, stdin=session,
                               capture_output=True, timeout=60)
        except subprocess.TimeoutExpired:
            return "--- timeout ---\n"
    try:
        messages = unframe(p.stdout)
    except ValueError as e:
        return f"--- bad framing: {e} ---\n"
    text = ""
    for m in messages:
        if str(m.get("id", "")).startswith(PAUSE_ID):
            continue
        info = m.get("result", {}) if isinstance(m.get("result"), dict) else {}
        if "serverInfo" in info:
            info["serverInfo"]["version"] = "$VERSION"
        text += json.dumps(m, indent=1, sort_keys=True, ensure_ascii=False) + "\n"
    stderr = p.stderr.decode("utf-8", "replace")
    if stderr:
        text += "--- stderr ---\n" + stderr
    return normalise(text) + f"--- exit {p.returncode} ---\n"


if __name__ == "__main__":
    sys.exit(golden_cases.main(__doc__, (".jsonl",), run))
