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
import argparse
import difflib
import pathlib
import shlex
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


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


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--culture", required=True, help="the culture binary")
    ap.add_argument("--update", action="store_true", help="rewrite the .out files")
    ap.add_argument("dirs", nargs="+", type=pathlib.Path)
    args = ap.parse_args()
    binary = str(pathlib.Path(args.culture).resolve())
    cases = sorted(c.resolve() for d in args.dirs for c in d.iterdir()
                   if c.suffix in (".repl", ".play"))
    if not cases:
        print("no cases found", file=sys.stderr)
        return 1
    failed = 0
    for case in cases:
        actual = run(binary, case)
        expected_path = case.with_name(case.name + ".out")
        if args.update:
            if not expected_path.exists() or expected_path.read_text() != actual:
                expected_path.write_text(actual)
                print(f"updated {expected_path.relative_to(ROOT)}")
            continue
        expected = expected_path.read_text() if expected_path.exists() else ""
        if actual != expected:
            failed += 1
            print(f"FAIL {case.relative_to(ROOT)}")
            sys.stdout.writelines(difflib.unified_diff(
                expected.splitlines(True), actual.splitlines(True),
                f"{expected_path.name} (expected)", "actual"))
    if not args.update:
        print(f"{len(cases) - failed}/{len(cases)} golden cases pass")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
