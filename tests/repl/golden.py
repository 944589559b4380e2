#!/usr/bin/env python3
"""Golden transcripts for `culture repl` and `culture play`.

Each case is a file beside its expected output (same name + `.out`):
  NAME.repl   a REPL script; its first line is `# culture: PATH` (relative to the repository).
              Run as `culture repl PATH --echo < NAME.repl`.
  NAME.play   the arguments of one `culture play` run, shell-quoted, on one line (comments with
              `#` and blank lines are ignored); paths are relative to the repository.
The expected output is stdout, then stderr after a `--- stderr ---` line (when there is any),
then `--- exit N ---`.

  golden.py --culture build/culture DIR...            check every case in the folders
  golden.py --culture build/culture DIR... --update   rewrite the expectations (review the diff)
"""
import pathlib
import shlex
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "support"))
import golden_cases  # noqa: E402

ROOT = golden_cases.ROOT


def command_for(binary, case):
    if case.suffix == ".repl":
        first = case.read_text().splitlines()[0]
        if not first.startswith("# culture:"):
            raise SystemExit(f"{case}: first line must be `# culture: PATH`")
        culture = first.split(":", 1)[1].strip()
        return [binary, "repl", culture, "--echo"], case.read_text()
    words = []
    for line in case.read_text().splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            words += shlex.split(line)
    return [binary, "play"] + words, None


def run(binary, case):
    cmd, stdin = command_for(binary, case)
    try:
        p = subprocess.run(cmd, cwd=ROOT, input=stdin if stdin is not None else "",
                           capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        return "--- timeout ---\n"
    text = p.stdout
    if p.stderr:
        text += "--- stderr ---\n" + p.stderr
    return text + f"--- exit {p.returncode} ---\n"


if __name__ == "__main__":
    sys.exit(golden_cases.main(__doc__, (".repl", ".play"), run))
