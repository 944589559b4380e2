"""The loop the transcript tests share (tests/repl/golden.py, tests/lsp/golden.py): find the
cases, run each, compare with NAME.out beside it (or rewrite it with --update), print a unified
diff per failure and a count. A script supplies its docstring, its case suffixes and a
run(binary, case) that returns the transcript as text.
"""
import argparse
import difflib
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main(description, suffixes, run):
    ap = argparse.ArgumentParser(description=description,
                                 formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--culture", required=True, help="the culture binary")
    ap.add_argument("--update", action="store_true", help="rewrite the .out files")
    ap.add_argument("dirs", nargs="+", type=pathlib.Path)
    args = ap.parse_args()
    binary = str(pathlib.Path(args.culture).resolve())
    cases = sorted(c.resolve() for d in args.dirs for c in d.iterdir() if c.suffix in suffixes)
    if not cases:
        print("no cases found", file=sys.stderr)
        return 1
    failed = 0
    for case in cases:
        actual = run(binary, case)
        expected_path = case.with_name(case.name + ".out")
        if args.update:
            if not expected_path.exists() or expected_path.read_text(encoding="utf-8") != actual:
                expected_path.write_text(actual, encoding="utf-8")
                print(f"updated {expected_path.relative_to(ROOT)}")
            continue
        expected = expected_path.read_text(encoding="utf-8") if expected_path.exists() else ""
        if actual != expected:
            failed += 1
            print(f"FAIL {case.relative_to(ROOT)}")
            sys.stdout.writelines(difflib.unified_diff(
                expected.splitlines(True), actual.splitlines(True),
                f"{expected_path.name} (expected)", "actual"))
    if not args.update:
        print(f"{len(cases) - failed}/{len(cases)} golden cases pass")
    return 1 if failed else 0
