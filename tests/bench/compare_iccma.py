#!/usr/bin/env python3
"""Side-by-side figures of `culture solve` and any ICCMA 2023 solver (README, solver section).

  tests/bench/compare_iccma.py SOLVER [--build build] [--ipafair LIB.so] [--queries N]
                                      [--repeats R] [--quick]

SOLVER is the path of an ICCMA 2023 solver binary (`SOLVER -p DS-PR -f FILE.i23 -a ARG`).
Run from anywhere; BUILD is a Release build of this repository (default: build/ next to it).

Per process (one process per query, DS-PR), three instance families:
  dense         the 100-argument conformance frameworks (tests/conformance/data/ds-pr, converted
                to i23), N queries spread evenly over (framework, argument);
  ground-truth  N ground-truth frameworks of random cultures (the pair's expansion minus the
                facts that fail for it, written by `bench_argu --export`), query motion.H.pro;
  iccma-size    the generated 20,000-argument framework of bench_argu, its hardest argument.
Each query is run R times by each solver, alternating, so that both see the same machine load.
Figures are medians over all runs of wall time and of CPU time (the child's user + system, from
wait4: the figure that holds on a shared machine). Every answer (first output line) must agree
with the other solver's and with the expected answer; a disagreement is exit status 1.

In process: bench_argu's rates (ground-truth workload, dense conformance set through one
FrameworkQueries per framework) and, with --ipafair, the other solver's rate on the same dense
frameworks through its IPAFAIR library (one solver per framework, built inside the timing, every
argument queried with an assumption), as ICCMA's incremental interface runs it.

The bars of issue 7 are printed at the end (per process faster on dense and ground-truth; in
process at least 2x on dense; ground-truth workload at least 200,000 queries per CPU-second).
"""

import argparse
import ctypes
import os
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]


def apx_to_i23(apx: pathlib.Path, out: pathlib.Path):
    """Writes `apx` as i23 (arguments numbered 1.. in order of declaration); returns the names
    in that order and the deduplicated attack list over 1-based ids."""
    names, ids, attacks = [], {}, set()
    for line in apx.read_text().splitlines():
        line = line.strip()
        m = re.fullmatch(r"arg\((\w+)\)\.", line)
        if m:
            ids[m.group(1)] = len(names) + 1
            names.append(m.group(1))
            continue
        m = re.fullmatch(r"att\((\w+),\s*(\w+)\)\.", line)
        if m:
            attacks.add((ids[m.group(1)], ids[m.group(2)]))
    attacks = sorted(attacks)
    out.write_text(f"p af {len(names)}\n" + "".join(f"{s} {t}\n" for s, t in attacks))
    return names, attacks


def run_once(cmd):
    """(stdout, stderr, exit status, wall seconds, CPU seconds) of one run of `cmd`. The child
    writes to files, not pipes, and is reaped with wait4 for its exact user + system time."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        proc = subprocess.Popen(cmd, stdout=out, stderr=err)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - start
        proc.returncode = os.waitstatus_to_exitcode(status)  # reaped: keep Popen from waiting
        out.seek(0)
        err.seek(0)
        return out.read(), err.read(), proc.returncode, wall, usage.ru_utime + usage.ru_stime


def per_process(family, queries, solvers, repeats):
    """queries: [(file, argument, expected)]; solvers: {label: argv prefix}. Returns
    {label: (median wall, median cpu)} and the number of disagreements."""
    wall = {k: [] for k in solvers}
    cpu = {k: [] for k in solvers}
    wrong = 0
    for file, arg, expected in queries:
        for _ in range(repeats):
            for label, prefix in solvers.items():
                out, err, rc, w, c = run_once(prefix + ["-p", "DS-PR", "-f", str(file), "-a",
                                                        arg])
                answer = out.decode(errors="replace").split("\n", 1)[0].strip()
                if rc != 0 or answer != expected:
                    wrong += 1
                    print(f"  {family}: {label} on {file.name} -a {arg}: exit {rc}, answered "
                          f"{answer!r}, expected {expected} {err.decode(errors='replace')[:200]}")
                wall[label].append(w)
                cpu[label].append(c)
    return {k: (statistics.median(wall[k]), statistics.median(cpu[k])) for k in solvers}, wrong


def ipafair_rate(lib_path, frameworks, answers):
    """Queries/s (wall, per CPU-second) of an IPAFAIR library on `frameworks`, and mismatches."""
    lib = ctypes.CDLL(str(lib_path))
    lib.ipafair_init.restype = ctypes.c_void_p
    lib.ipafair_release.argtypes = [ctypes.c_void_p]
    lib.ipafair_set_semantics.argtypes = [ctypes.c_void_p, ctypes.c_int]
    lib.ipafair_add_argument.argtypes = [ctypes.c_void_p, ctypes.c_int32]
    lib.ipafair_add_attack.argtypes = [ctypes.c_void_p, ctypes.c_int32, ctypes.c_int32]
    lib.ipafair_assume.argtypes = [ctypes.c_void_p, ctypes.c_int32]
    lib.ipafair_solve_skept.argtypes = [ctypes.c_void_p]
    lib.ipafair_solve_skept.restype = ctypes.c_int
    preferred = 2  # the IPAFAIR semantics enum: admissible, complete, preferred, ...
    queries = wrong = 0
    start, cpu = time.perf_counter(), time.process_time()
    for name, (names, attacks) in frameworks.items():
        s = lib.ipafair_init()
        lib.ipafair_set_semantics(s, preferred)
        for a in range(1, len(names) + 1):
            lib.ipafair_add_argument(s, a)
        for a, b in attacks:
            lib.ipafair_add_attack(s, a, b)
        for a in range(1, len(names) + 1):
            lib.ipafair_assume(s, a)
            status = lib.ipafair_solve_skept(s)
            queries += 1
            expected = answers.get((name, names[a - 1]))
            if status not in (10, 20) or (expected and (status == 10) != (expected == "YES")):
                wrong += 1
        lib.ipafair_release(s)
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    return queries / wall, queries / cpu, queries, wrong


def bench_argu_rates(bench, quick):
    """The in-process rates printed by bench_argu (queries per CPU-second)."""
    args = [str(bench), str(ROOT / "tests/conformance/data")] + (["--quick"] if quick else [])
    text = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    sys.stdout.write("".join("  | " + line + "\n" for line in text.splitlines()))
    workload = re.search(r"DS-PR motion\.H\.pro: median \d+ queries/s wall, (\d+) per CPU", text)
    dense = re.search(r"one FrameworkQueries per framework: \d+ queries: median (\d+) queries/s "
                      r"wall, (\d+) per CPU", text)
    return (int(workload.group(1)) if workload else None,
            (int(dense.group(1)), int(dense.group(2))) if dense else None)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("solver", help="an ICCMA 2023 solver binary")
    ap.add_argument("--build", default=str(ROOT / "build"), help="Release build directory")
    ap.add_argument("--ipafair", help="the other solver's IPAFAIR shared library (in process)")
    ap.add_argument("--queries", type=int, default=100, help="queries per family (default 100)")
    ap.add_argument("--repeats", type=int, default=3, help="runs of each query (default 3)")
    ap.add_argument("--quick", action="store_true", help="bench_argu --quick (rough rates)")
    opt = ap.parse_args()

    build = pathlib.Path(opt.build).resolve()
    culture = build / "culture"
    bench = build / "tests/bench/bench_argu"
    other = pathlib.Path(opt.solver).resolve()
    for path in (culture, bench, other):
        if not os.access(path, os.X_OK):
            sys.exit(f"compare_iccma: {path} is not an executable (build first: "
                     "cmake --build BUILD --target culture bench_argu)")
    label = other.name
    solvers = {"culture": [str(culture), "solve"], label: [str(other)]}
    conformance = ROOT / "tests/conformance/data/ds-pr"
    answers = {}
    for line in (conformance / "answers.tsv").read_text().splitlines():
        inst, arg, ans = line.split("\t")
        answers[(inst.removesuffix(".apx"), arg)] = ans

    with tempfile.TemporaryDirectory(prefix="compare_iccma.") as tmp:
        tmp = pathlib.Path(tmp)
        frameworks, dense = {}, []
        for apx in sorted(conformance.glob("*.apx")):
            frameworks[apx.stem] = apx_to_i23(apx, tmp / (apx.stem + ".i23"))
        every = [(inst, i) for inst in frameworks for i in range(len(frameworks[inst][0]))]
        step = max(1, len(every) // opt.queries)
        for inst, i in every[::step][: opt.queries]:
            name = frameworks[inst][0][i]
            dense.append((tmp / (inst + ".i23"), str(i + 1), answers[(inst, name)]))
        subprocess.run([str(bench), "--export", str(tmp / "gt"), str(opt.queries)], check=True,
                       stdout=subprocess.DEVNULL)
        ground, iccma = [], []
        for line in (tmp / "gt/queries.tsv").read_text().splitlines():
            file, arg, ans = line.split("\t")
            (iccma if file == "iccma-size.i23" else ground).append((tmp / "gt" / file, arg, ans))

        print(f"per process, DS-PR, {opt.repeats} runs per query, medians (wall / CPU ms):")
        base = {}
        for what, cmd in (("/bin/true", ["/bin/true"]), ("culture --version",
                                                          [str(culture), "--version"])):
            runs = [run_once(cmd)[3:] for _ in range(20)]
            base[what] = (statistics.median(r[0] for r in runs),
                          statistics.median(r[1] for r in runs))
            print(f"  {what:<18} {1e3 * base[what][0]:7.2f} / {1e3 * base[what][1]:6.2f}")
        results, wrong = {}, 0
        for family, qs in (("dense", dense), ("ground-truth", ground), ("iccma-size", iccma)):
            results[family], bad = per_process(family, qs, solvers, opt.repeats)
            wrong += bad
            (cw, cc), (ow, oc) = results[family]["culture"], results[family][label]
            print(f"  {family:<13} {len(qs):4} queries: culture {1e3 * cw:7.2f} / {1e3 * cc:6.2f}"
                  f"   {label} {1e3 * ow:7.2f} / {1e3 * oc:6.2f}   ratio (other / culture) "
                  f"wall {ow / cw:.2f}x, CPU {oc / cc:.2f}x")

    print("in process (bench_argu):")
    workload, ours = bench_argu_rates(bench, opt.quick)
    theirs = None
    if opt.ipafair:
        rate, cpu_rate, n, bad = ipafair_rate(opt.ipafair, frameworks, answers)
        wrong += bad
        theirs = (rate, cpu_rate)
        print(f"  {label} through IPAFAIR ({pathlib.Path(opt.ipafair).name}), dense, one solver per "
              f"framework: {n} queries: {rate:.0f} queries/s wall, {cpu_rate:.0f} per "
              f"CPU-second ({bad} wrong)")

    print("bars:")

    def bar(text, ok):
        print(f"  [{'ok' if ok else 'FAILS'}] {text}")

    for family in ("dense", "ground-truth"):
        (cw, cc), (ow, oc) = results[family]["culture"], results[family][label]
        bar(f"per process, {family}: culture faster than {label} (CPU {1e3 * cc:.2f} vs "
            f"{1e3 * oc:.2f} ms, wall {1e3 * cw:.2f} vs {1e3 * ow:.2f} ms)", cc < oc and cw < ow)
    if ours and theirs:
        bar(f"in process, dense: culture at least 2x {label} ({ours[1]} vs {theirs[1]:.0f} "
            f"per CPU-second: {ours[1] / theirs[1]:.2f}x)", ours[1] >= 2 * theirs[1])
    if workload:
        bar(f"ground-truth workload at least 200,000 queries per CPU-second ({workload})",
            workload >= 200000)
    if wrong:
        print(f"compare_iccma: {wrong} answer(s) disagree")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
