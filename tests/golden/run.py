#!/usr/bin/env python3
"""Golden tests: run the `culture` binary on every case and compare with the expected output.

A case is a file `tests/golden/good/NAME.culture` (must compile: every command exits 0) or
`tests/golden/bad/NAME.culture` (must be rejected with diagnostics, never a crash or a hang).
Its expectation is `NAME.expected` beside it: for each command, the command line, stdout,
stderr and the exit code. Commands come from `// run: ARGS` lines in the case (the case file is
appended to ARGS unless ARGS contains `{file}`, which it replaces, or `{nofile}`, which it
drops); without any, a case runs `check`. The example cultures are cases too (`examples/NAME`,
expectations in `tests/golden/examples/`): check, dumps and exports.

Malformed inputs too big or too odd to commit (a 10 MB line, 10,000-deep nesting, binary
garbage) are generated at test time by the functions in GENERATED; their expectations live in
`tests/golden/generated/NAME.expected`.

    run.py --culture build/culture             run every case, print a diff per failure
    run.py --culture build/culture --update    rewrite every expectation (review `git diff`!)
    run.py --culture build/culture --case bad/E021_unknown_name
    run.py --list                              case names, one a line (for CTest)
    run.py --coverage                          every code of compiler/diagnostics.def is hit

Commands run in the case's folder with a relative file name, `-I tests/golden/modules` (modules
the cases import), no $CULTURE_PATH and no colour, and paths in the output are rewritten to
`<modules>/`, `<stdlib>/`, `<root>/`, so that the output does not depend on the machine.
"""

import argparse
import difflib
import os
import random
import re
import shlex
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
KINDS = ("good", "bad")
# What every example culture is checked with.
EXAMPLE_COMMANDS = ["check", "dump --af", "dump --bytecode", "export --format i23",
                    "export --format apx"]
TIMEOUT_SECONDS = 60  # a hang is a failure; generous because sanitizer builds are slow
LONG_LINE = 300       # output lines longer than this are summarised (the 10 MB line case)


# --- Generated malformed inputs -------------------------------------------------------------

def gen_long_line() -> bytes:
    # A valid header, then a single 10 MB line of identifiers: the lexer and the diagnostic
    # renderer must cope (one error, a truncated excerpt), not print 10 MB or stall.
    return b"culture long\n" + b"feature " + b"x" * (10 * 1024 * 1024) + b"\n"


def gen_long_string() -> bytes:
    # A 10 MB string literal that never ends.
    return b'culture long\nmotion M "' + b"s" * (10 * 1024 * 1024) + b"\n"


def gen_deep_parens() -> bytes:
    # 10,000 nested parentheses in a verifier: must be E004, not a stack overflow.
    depth = 10_000
    expr = b"(" * depth + b"self.x > 0" + b")" * depth
    return (b"culture deep\nfeature x: int 0..9\nmotion M \"m\"\n"
            b"argument A \"a\" {\n    fact: " + expr + b"\n    attacks M\n}\n")


def gen_deep_not() -> bytes:
    # 10,000 prefix operators: recursion through a different grammar rule.
    return (b"culture deep\nfeature x: int 0..9\nmotion M \"m\"\n"
            b"argument A \"a\" {\n    fact: " + b"not " * 10_000 + b"self.x > 0\n    attacks M\n}\n")


def gen_deep_if() -> bytes:
    # 10,000 nested if-then-else, the right-recursive rule.
    depth = 10_000
    expr = b"if true then " * depth + b"self.x > 0" + b" else false" * depth
    return (b"culture deep\nfeature x: int 0..9\nmotion M \"m\"\n"
            b"argument A \"a\" {\n    fact: " + expr + b"\n    attacks M\n}\n")


def deep_fact(expr: bytes) -> bytes:
    return (b"culture deep\nfeature x: int 0..9\nmotion M \"m\"\n"
            b"argument A \"a\" {\n    fact: " + expr + b"\n    attacks M\n}\n")


def gen_deep_implies() -> bytes:
    # 30,000 right-associated `implies`: the generated parser recursed once per operator and
    # overflowed the stack (no bracket, prefix or `if` to count).
    return deep_fact(b" implies ".join([b"self.x > 0"] * 30_000))


def gen_deep_in_range() -> bytes:
    # `x in x in ... 1..2`: the middle operand of a range test is a full expression.
    return deep_fact(b"self.x in " * 30_000 + b"0..1 .. 2")


def gen_deep_not_compare() -> bytes:
    # `not a == not b == ...`: each `not` opens an operand that swallows the rest.
    return deep_fact(b" == ".join([b"not true"] * 30_000))


def gen_long_operator_chains() -> bytes:
    # Flat chains of 3,000 `and`, `or` and `+` operands: must be rejected (E004, the tree is
    # too tall) in linear time; walking a chain's operands by index is quadratic.
    n = 3000
    terms_and = b" and ".join([b"self.x > 0"] * n)
    terms_or = b" or ".join([b"self.x > 0"] * n)
    terms_add = b" + ".join([b"self.x"] * n)
    return (b"culture chains\nfeature x: int 0..9\nmotion M \"m\"\n"
            b"argument A \"a\" { fact: " + terms_and + b" attacks M }\n"
            b"argument B \"b\" { fact: " + terms_or + b" attacks M }\n"
            b"argument C \"c\" { fact: " + terms_add + b" > 3 attacks M }\n")


def gen_binary_garbage() -> bytes:
    # Deterministic random bytes, NULs and invalid UTF-8 included.
    rng = random.Random(20240501)
    return bytes(rng.randrange(256) for _ in range(4096))


def gen_garbage_after_header() -> bytes:
    rng = random.Random(7)
    return b"culture g\n" + bytes(rng.randrange(256) for _ in range(2048))


def gen_too_many_errors() -> bytes:
    # 500 arguments attacking an unknown target: the error limit (E057) stops the flood.
    lines = [b"culture many", b"motion M \"m\""]
    for i in range(500):
        lines.append(b"argument A%d \"a\" { fact: true attacks Nowhere }" % i)
    return b"\n".join(lines) + b"\n"


def gen_many_arguments_ok() -> bytes:
    # 2,000 well-formed arguments in a chain: a large valid input must compile.
    lines = [b"culture chain", b"feature x: int 0..100", b"motion M \"m\""]
    previous = b"M"
    for i in range(2000):
        name = b"A%d" % i
        lines.append(b"argument %s \"a\" cost 1 { fact: self.x >= other.x attacks %s }"
                     % (name, previous))
        previous = name
    return b"\n".join(lines) + b"\n"


def gen_attacks_below(arguments: int) -> bytes:
    # Every argument attacks all those before it: n(n-1)/2 attacks from a source linear in n.
    lines = [b"culture dense", b"feature x: int 0..100", b"motion A0 \"m\""]
    for i in range(1, arguments):
        lines.append(b"argument A%d \"a\" { fact: self.x > other.x attacks below }" % i)
    return b"\n".join(lines) + b"\n"


def gen_attacks_at_limit() -> bytes:
    # 1,414 arguments: 998,991 attacks, the largest `below` culture under the limit of
    # 1,000,000 attacks (kMaxCultureAttacks): accepted.
    return gen_attacks_below(1414)


def gen_attacks_past_limit() -> bytes:
    # One argument more: its `below` brings the attacks to 1,000,405, E059 at that clause. Before
    # the limit, 10,000 such arguments (50 million attacks) took 67 s and 2.9 GB (issue #9).
    return gen_attacks_below(1415)


def gen_agent_values_past_limit() -> bytes:
    # Every agent holds a value for every feature, defaults included: 2,000 features and 2,001
    # empty agents (a 94 KB source) would hold 4,002,000 values, past the limit of 4,000,000
    # (kMaxAgentValues): E061 at the last agent. 4,000 x 10,000 (284 KB) took 327 MB to check
    # and built a 161 MB .cbin before the limit (issue #9).
    lines = [b"culture wide"]
    lines += [b"feature f%d: bool default false" % i for i in range(2000)]
    lines += [b"motion M \"m\"", b"argument X \"x\" { fact: self.f0 attacks M }"]
    lines += [b"agent a%d {}" % i for i in range(2001)]
    return b"\n".join(lines) + b"\n"


def gen_cbin_too_large() -> bytes:
    # Near two limits at once (998,991 attacks: 40 MB of a .cbin; 1.97 million verifier
    # operations: 22 MB), with sentences of 6,000 characters (8.5 MB): each limit alone keeps a
    # .cbin under the 64 MiB input limit, together they make 71 MB. `check` accepts the culture;
    # `build` refuses to write what `play` could not read.
    lines = [b"// run: build {file} -o cbin_too_large.cbin", b"culture big",
             b"feature x: int 0..100", b"def g0(v: int) = v + v"]
    lines += [b"def g%d(v: int) = g%d(v) + g%d(v)" % (k, k - 1, k - 1) for k in range(1, 16)]
    lines.append(b"motion A0 \"m\"")
    sentence = b"s" * 6000
    for i in range(1, 1414):
        fact = b"self.x > other.x"
        if i <= 5:
            fact = b"g15(other.x) + g14(self.x) > 0 hypothesis: g15(self.x) + g14(self.x) > 0"
        lines.append(b"argument A%d \"%s\" { fact: %s attacks below }" % (i, sentence, fact))
    return b"\n".join(lines) + b"\n"


def gen_enum_values_past_limit() -> bytes:
    # Each enum feature holds its type's values: 1,001 features of a 1,000-value enum (a 30 KB
    # source) would hold 1,001,000, past the limit of 1,000,000 (kMaxFeatureValues): E062 at
    # the last feature's type. 1,000 features of a 10,000-value enum (96 KB) took 322 MB to
    # check before the limit (issue #9).
    lines = [b"culture enums", b"type E = enum {" + b", ".join(b"v%d" % i for i in range(1000)) + b"}"]
    lines += [b"feature f%d: E default v0" % i for i in range(1001)]
    lines += [b"motion M \"m\"", b"argument X \"x\" { fact: self.f0 == v1 attacks M }"]
    return b"\n".join(lines) + b"\n"


def gen_nul_in_comment() -> bytes:
    return b"culture nul\n// a comment with a NUL \x00 inside\nmotion M \"m\"\n"


def gen_invalid_utf8() -> bytes:
    # Invalid UTF-8 in a string, a comment and between tokens (a stray continuation byte, an
    # overlong form, a surrogate, a truncated sequence): E008 at each run, never a crash later
    # (export --format json used to die on it).
    return (b"culture u\n// comment \xc3\x28 with a bad pair\n"
            b"motion M \"bad \xff\xfe here\"\n"
            b"argument A \"overlong \xc0\xaf and surrogate \xed\xa0\x80\" { fact: true attacks M }\n"
            b"argument B \"cut \xe2\x82\" { fact: true attacks M } \x80\n")


def gen_control_in_strings() -> bytes:
    # NUL, ESC sequences, BEL, DEL, a C1 control (U+009B, the one-byte CSI) and a right-to-left
    # override in strings: E009, one per literal. A tab is allowed.
    return (b"culture c \"tab\tok\"\n"
            b"motion M \"nul \x00 inside\"\n"
            b"argument A \"esc \x1b[2J\x1b[31m red\" { fact: true attacks M }\n"
            b"argument B \"bell \x07 del \x7f\" { fact: true attacks M }\n"
            b"argument C \"c1 \xc2\x9b2J\" { fact: true attacks M }\n"
            b"argument D \"rtl \xe2\x80\xae txt\" { fact: true attacks M }\n"
            b"argument E \"fine: caf\xc3\xa9, \xe2\x82\xac, \xf0\x9f\x99\x82\" { fact: true attacks M }\n")


GENERATED = {
    "long_line": gen_long_line,
    "long_unterminated_string": gen_long_string,
    "deep_parens": gen_deep_parens,
    "deep_not": gen_deep_not,
    "deep_if": gen_deep_if,
    "deep_implies": gen_deep_implies,
    "deep_in_range": gen_deep_in_range,
    "deep_not_compare": gen_deep_not_compare,
    "long_operator_chains": gen_long_operator_chains,
    "binary_garbage": gen_binary_garbage,
    "garbage_after_header": gen_garbage_after_header,
    "too_many_errors": gen_too_many_errors,
    "many_arguments_ok": gen_many_arguments_ok,
    "attacks_at_limit": gen_attacks_at_limit,
    "attacks_past_limit": gen_attacks_past_limit,
    "agent_values_past_limit": gen_agent_values_past_limit,
    "cbin_too_large": gen_cbin_too_large,
    "enum_values_past_limit": gen_enum_values_past_limit,
    "nul_in_comment": gen_nul_in_comment,
    "invalid_utf8": gen_invalid_utf8,
    "control_in_strings": gen_control_in_strings,
}
# Generated inputs that are valid cultures (the others must be rejected).
GENERATED_GOOD = {"many_arguments_ok", "nul_in_comment", "attacks_at_limit"}
# Generated cases too big for a sanitizer build in reasonable time (CTest label `slow`): the two
# at the attack and .cbin limits take 40-60 s under ASan on a loaded machine, 2-5 s in Release.
SLOW = {"long_line", "long_unterminated_string", "attacks_at_limit", "cbin_too_large"}


# --- Cases ------------------------------------------------------------------------------------

class Case:
    def __init__(self, name, kind, source_path=None, generator=None):
        self.name = name              # "good/seat", "bad/E021_unknown_name", "generated/long_line"
        self.kind = kind              # "good", "bad", "examples" or "generated"
        self.source_path = source_path
        self.generator = generator

    @property
    def must_compile(self) -> bool:
        if self.kind == "generated":
            return self.name.split("/", 1)[1] in GENERATED_GOOD
        return self.kind in ("good", "examples")

    @property
    def expected_path(self) -> Path:
        if self.kind in ("generated", "examples"):
            return HERE / self.kind / (self.name.split("/", 1)[1] + ".expected")
        return self.source_path.with_suffix(".expected")


def discover():
    cases = []
    for kind in KINDS:
        for path in sorted((HERE / kind).glob("*.culture")):
            cases.append(Case(f"{kind}/{path.stem}", kind, source_path=path))
    for path in sorted((ROOT / "examples").glob("*.culture")):
        cases.append(Case(f"examples/{path.stem}", "examples", source_path=path))
    for name, generator in GENERATED.items():
        cases.append(Case(f"generated/{name}", "generated", generator=generator))
    return cases


def commands_of(text: bytes):
    """The `// run: ARGS` directives of a case, or the default `check`."""
    found = []
    for line in text.decode("utf-8", errors="replace").lstrip("\ufeff").splitlines()[:40]:
        match = re.match(r"\s*//\s*run:\s*(.*\S)\s*$", line)
        if match:
            found.append(match.group(1))
    return found or ["check"]


def summarise_line(line: str) -> str:
    if len(line) <= LONG_LINE:
        return line
    return f"{line[:120]}... <{len(line)} characters in all>"


def normalise(text: bytes, folder: Path) -> str:
    out = text.decode("utf-8", errors="backslashreplace")
    out = out.replace("\r\n", "\n")
    for path, label in ((folder, "."), (HERE / "modules", "<modules>"),
                        (ROOT / "stdlib", "<stdlib>"), (ROOT, "<root>")):
        out = out.replace(str(path) + "/", label + "/")
    return "\n".join(summarise_line(line) for line in out.split("\n"))


class Failure(Exception):
    pass


def run_command(culture: str, args: str, file_name: str, folder: Path):
    argv = shlex.split(args.replace("{file}", file_name).replace("{nofile}", ""))
    if "{file}" not in args and "{nofile}" not in args:
        argv.append(file_name)
    full = [culture, "-I", str(HERE / "modules"), *argv]
    env = {k: v for k, v in os.environ.items() if k not in ("CULTURE_PATH",)}
    env["NO_COLOR"] = "1"
    try:
        done = subprocess.run(full, cwd=folder, capture_output=True, timeout=TIMEOUT_SECONDS,
                              env=env)
    except subprocess.TimeoutExpired:
        raise Failure(f"`culture {' '.join(argv)}` did not finish in {TIMEOUT_SECONDS} s (hang?)")
    stdout = normalise(done.stdout, folder)
    stderr = normalise(done.stderr, folder)
    if done.returncode < 0 or done.returncode > 2:
        raise Failure(f"`culture {' '.join(argv)}` crashed or failed internally "
                      f"(exit {done.returncode}):\n{stderr[-4000:]}")
    if "Sanitizer" in stderr or "runtime error:" in stderr:
        raise Failure(f"`culture {' '.join(argv)}`: sanitizer report:\n{stderr[-4000:]}")
    return argv, stdout, stderr, done.returncode


def transcript(culture: str, case: Case, scratch: Path) -> str:
    if case.kind == "generated":
        text = case.generator()
        folder = scratch / "generated"
        folder.mkdir(exist_ok=True)
        file_name = case.name.split("/", 1)[1] + ".culture"
        (folder / file_name).write_bytes(text)
    else:
        text = case.source_path.read_bytes()
        folder = case.source_path.parent
        file_name = case.source_path.name
    blocks = []
    commands = EXAMPLE_COMMANDS if case.kind == "examples" else commands_of(text)
    for args in commands:
        argv, stdout, stderr, status = run_command(culture, args, file_name, folder)
        if case.must_compile and status != 0:
            raise Failure(f"good case: `culture {' '.join(argv)}` exited {status}:\n{stderr}")
        if not case.must_compile and args == "check" and status == 0 and "warning[" not in stderr:
            raise Failure("bad case: `culture check` accepted it without a diagnostic")
        blocks.append(f"$ culture {' '.join(argv)}\n{stdout}"
                      f"{'' if stdout.endswith(chr(10)) or not stdout else chr(10)}"
                      f"--- stderr\n{stderr}"
                      f"{'' if stderr.endswith(chr(10)) or not stderr else chr(10)}"
                      f"--- exit {status}\n")
    return "\n".join(blocks)


def run_case(culture: str, case: Case, update: bool, scratch: Path) -> bool:
    try:
        actual = transcript(culture, case, scratch)
    except Failure as failure:
        print(f"FAIL {case.name}: {failure}")
        return False
    expected_path = case.expected_path
    if update:
        expected_path.parent.mkdir(parents=True, exist_ok=True)
        old = expected_path.read_text() if expected_path.exists() else None
        if old != actual:
            expected_path.write_text(actual)
            print(f"updated {expected_path.relative_to(ROOT)}")
        return True
    if not expected_path.exists():
        print(f"FAIL {case.name}: no expectation {expected_path.relative_to(ROOT)} "
              f"(run with --update, then review git diff)")
        return False
    expected = expected_path.read_text()
    if expected == actual:
        return True
    diff = difflib.unified_diff(expected.splitlines(keepends=True),
                                actual.splitlines(keepends=True),
                                f"{case.name} (expected)", f"{case.name} (actual)")
    print(f"FAIL {case.name}:\n{''.join(diff)}")
    return False


# Codes no input can trigger today, with the reason; coverage reports them instead of failing.
UNREACHABLE: dict[str, str] = {}


def readme_table_matches(table: str) -> bool:
    """compiler/README.md's code table says exactly what compiler/diagnostics.def says."""
    entries = re.findall(r'^DIAGNOSTIC\((\w+),\s*(\w+),\s*"((?:[^"\\]|\\.)*)"\)', table, flags=re.M)
    want = [f"| {code} | {severity.lower()} | {text.replace(chr(92) + chr(34), chr(34))} |"
            for code, severity, text in entries]
    readme = (ROOT / "compiler" / "README.md").read_text()
    have = [line.strip() for line in readme.splitlines() if re.match(r"^\| [EW]\d{3} \|", line)]
    if have != want:
        print("FAIL coverage: compiler/README.md's code table differs from compiler/diagnostics.def;"
              " the table should read:")
        print("\n".join(want))
        return False
    return True


def coverage() -> bool:
    """Every code in compiler/diagnostics.def appears in at least one bad/generated expectation,
    and compiler/README.md's table of codes matches the .def file."""
    table = (ROOT / "compiler" / "diagnostics.def").read_text()
    if not readme_table_matches(table):
        return False
    codes = re.findall(r"^DIAGNOSTIC\((\w+),", table, flags=re.M)
    seen = set()
    for path in list((HERE / "bad").glob("*.expected")) + list((HERE / "generated").glob("*.expected")):
        seen.update(re.findall(r"(?:error|warning)\[(\w+)\]", path.read_text()))
    for code, reason in UNREACHABLE.items():
        if code in seen:
            print(f"coverage: {code} is listed as unreachable but a case emits it; drop it from "
                  f"UNREACHABLE")
            return False
        print(f"coverage: {code} not exercised: {reason}")
    missing = [code for code in codes if code not in seen and code not in UNREACHABLE]
    if missing:
        print("FAIL coverage: no bad case emits " + ", ".join(missing))
        return False
    print(f"coverage: {len(codes) - len(UNREACHABLE)} of {len(codes)} diagnostic codes are "
          f"exercised")
    return True


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--culture", help="path of the culture binary")
    parser.add_argument("--update", action="store_true", help="rewrite the expectations")
    parser.add_argument("--case", action="append", default=[], help="run only this case")
    parser.add_argument("--list", action="store_true", help="list case names (NAME [slow])")
    parser.add_argument("--coverage", action="store_true", help="check diagnostic coverage")
    options = parser.parse_args()

    cases = discover()
    if options.list:
        for case in cases:
            slow = case.kind == "generated" and case.name.split("/", 1)[1] in SLOW
            print(case.name + (" slow" if slow else ""))
        return 0
    if options.coverage:
        return 0 if coverage() else 1
    if not options.culture:
        parser.error("--culture is required")
    culture = str(Path(options.culture).resolve())
    if options.case:
        wanted = set(options.case)
        unknown = wanted - {case.name for case in cases}
        if unknown:
            parser.error("unknown case(s): " + ", ".join(sorted(unknown)))
        cases = [case for case in cases if case.name in wanted]

    with tempfile.TemporaryDirectory(prefix="culture-golden-") as scratch:
        results = [run_case(culture, case, options.update, Path(scratch)) for case in cases]
    failed = results.count(False)
    if len(cases) > 1 or failed:
        print(f"{len(cases) - failed}/{len(cases)} golden cases pass")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
