#!/usr/bin/env python3
"""Checks the library layering over the CMake files and the #includes.

  python3 tests/layering/check.py [REPO]      exit 0 if the layering holds, 1 with the reasons

It reads every CMakeLists.txt for add_library(NAME ...), the folder whose include/ the library
publishes, and target_link_libraries(NAME ...). Then:
  1. every rule in RULES holds over the transitive link graph;
  2. every `#include "culture/<sub>/..."` in a library's sources names a header of the library
     itself or of a library it links (directly or transitively): a header reached without a link
     is a hidden dependency the graph does not show.
  3. README.md's architecture diagram names every library and no other, and each arrow `A ─> B`
     on a line of it is a link of A (direct or transitive): the diagram is checked against the
     CMake targets.
Programs (add_executable) are not checked: the driver is allowed to link both sides.

  python3 tests/layering/check.py REPO --inject A B    the same with a link A -> B added (the
                                                        test that a back-edge is caught)
"""

import pathlib
import re
import sys

# (library, forbidden library or group, why). Groups: "compiler" is every library under compiler/
# and grammar/, "runtime" every one under runtime/, "sim" every one under sim/, "above_results"
# every runtime library but culture_base, culture_io and culture_results itself.
RULES = [
    ("runtime", "compiler", "the runtime loads compiled cultures; it never links the compiler"),
    ("culture_base", "*", "culture_base is the bottom layer: it depends on nothing"),
    ("culture_dialogue", "culture_random", "dialogues need the RNG (culture_base), not the "
     "random-culture generator"),
    ("culture_vm", "culture_dialogue", "the VM sits below the dialogue engine"),
    ("culture_model", "culture_vm", "the model is plain data below the VM"),
    ("culture_argu", "culture_dialogue", "the solver sits below the dialogue engine"),
    ("culture_argu", "culture_model", "the solver takes a plain framework, as ICCMA solvers do; "
     "mapping a culture pair to a framework lives with the dialogue's objective"),
    ("culture_agents", "culture_repl", "agents sit below the REPL (and need no terminal)"),
    ("culture_experiment", "culture_repl", "experiments need no terminal"),
    ("runtime", "sim", "the runtime sits below the simulator: no runtime library links sim/"),
    ("compiler", "sim", "the compiler knows nothing of the simulator"),
    ("culture_sim", "culture_repl", "the simulator's library needs no terminal (libedit)"),
    ("culture_sim", "culture_study", "the simulator's library is apart from its study (runner)"),
    ("culture_sim", "culture_results", "the simulator's library is apart from the store"),
    ("culture_sim", "culture_sim_views", "the library is apart from its views (SVG, replay)"),
    ("culture_sim", "culture_sim_study", "the library is apart from its study and report"),
    ("culture_sim_views", "culture_study", "one trial's views need no study"),
    ("culture_sim_views", "culture_results", "one trial's views need no store"),
    ("culture_results", "above_results", "the store links no culture library but base and io"),
]

# Libraries the README diagram need not show: build helpers and the MPI transport's objects.
NOT_DRAWN = {"culture_fmt", "culture_warnings", "culture_version", "culture_driver",
             "culture_study_gather", "culture_study_gather_mpi", "culture_grammar"}

# Exceptions that are known and scheduled to go (library, forbidden, why it is still there).
ALLOWED: list[tuple[str, str, str]] = []

LIB_RE = re.compile(r"add_library\(\s*([A-Za-z0-9_]+)")
EXE_RE = re.compile(r"add_executable\(\s*([A-Za-z0-9_]+)")
LINK_RE = re.compile(r"target_link_libraries\(\s*([A-Za-z0-9_]+)([^)]*)\)", re.S)
INCDIR_RE = re.compile(r"target_include_directories\(\s*([A-Za-z0-9_]+)\s+(?:SYSTEM\s+)?"
                       r"(?:PUBLIC|INTERFACE)\s+include\b")
INCLUDE_RE = re.compile(r'^\s*#\s*include\s+"(culture/[a-z_]+)/', re.M)


def scan(repo):
    libs = {}  # name -> folder
    links = {}  # name -> set of names
    publishes = {}  # "culture/<sub>" -> name
    programs = set()  # folders of executables (not checked)
    for cm in sorted(repo.glob("**/CMakeLists.txt")):
        rel = cm.relative_to(repo)
        if rel.parts[0].startswith("build") or rel.parts[0] in ("tests", ".git"):
            continue
        text = re.sub(r"#[^\n]*", "", cm.read_text())
        for name in LIB_RE.findall(text):
            if cm.parent != repo:  # the root only defines interface helpers (culture_warnings)
                libs[name] = cm.parent
        if EXE_RE.search(text):
            programs.add(cm.parent)
        for name, body in LINK_RE.findall(text):
            words = [w for w in body.split() if w not in ("PUBLIC", "PRIVATE", "INTERFACE")]
            links.setdefault(name, set()).update(w for w in words if w.startswith("culture_"))
        for name in INCDIR_RE.findall(text):
            inc = cm.parent / "include" / "culture"
            if inc.is_dir():
                for sub in inc.iterdir():
                    publishes["culture/" + sub.name] = name
    for name in links:
        links[name].discard("culture_warnings")
    return libs, links, publishes, programs


def owner_of(path, libs, programs):
    """The library whose folder is the nearest ancestor of `path` (None for a program's file)."""
    folders = {folder: name for name, folder in libs.items()}
    for parent in path.parents:
        if parent in programs:
            return None
        if parent in folders:
            return folders[parent]
    return None


def closure(links, name):
    seen, todo = set(), [name]
    while todo:
        for dep in links.get(todo.pop(), ()):
            if dep not in seen:
                seen.add(dep)
                todo.append(dep)
    return seen


def top_folder(repo, folder):
    parts = folder.relative_to(repo).parts
    return parts[0] if parts else ""


def group(repo, libs, which):
    if which == "runtime":
        return {n for n, d in libs.items() if top_folder(repo, d) == "runtime"}
    if which == "sim":
        return {n for n, d in libs.items() if top_folder(repo, d) == "sim"}
    if which == "above_results":
        return {n for n, d in libs.items() if top_folder(repo, d) == "runtime"} - {
            "culture_base", "culture_io", "culture_results"}
    if which == "compiler": # the driver's objects (compiler/driver) link every side
        return {n for n, d in libs.items()
                if top_folder(repo, d) in ("compiler", "grammar") and n != "culture_driver"}
    return {which}


def check_diagram(repo, libs, links):
    """README.md's architecture diagram against the targets (rule 3)."""
    text = (repo / "README.md").read_text()
    match = re.search(r"## Architecture\n.*?```\n(.*?)```", text, re.S)
    if not match:
        return ["README.md: no diagram under ## Architecture"]
    diagram = match.group(1)
    drawn = set(re.findall(r"\b(culture_[a-z_]+)\b", diagram))
    errors = []
    for name in sorted(drawn - set(libs) - NOT_DRAWN):
        errors.append(f"README.md diagram: {name} is not a library of the CMake files")
    for name in sorted(set(libs) - drawn - NOT_DRAWN):
        errors.append(f"README.md diagram: library {name} is missing")
    for line in diagram.splitlines():
        names = re.findall(r"(culture_[a-z_]+)|(─>)", line)
        tokens = [n or "->" for n, arrow in names]
        for i in range(len(tokens) - 2):
            a, arrow, b = tokens[i], tokens[i + 1], tokens[i + 2]
            if a != "->" and arrow == "->" and b != "->" and a in libs and b in libs:
                if b not in closure(links, a):
                    errors.append(f"README.md diagram: {a} ─> {b}, but {a} does not link {b}")
    return errors


def main():
    repo = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    libs, links, publishes, programs = scan(repo)
    if "culture_model" not in libs:
        print(f"{repo}: no culture_model library found: not the culture repository?")
        return 1
    if "--inject" in sys.argv:
        at = sys.argv.index("--inject")
        links.setdefault(sys.argv[at + 1], set()).add(sys.argv[at + 2])
        print(f"injected: {sys.argv[at + 1]} -> {sys.argv[at + 2]}")
    allowed = {(a, b) for a, b, _ in ALLOWED}
    errors = check_diagram(repo, libs, links)
    for who, forbidden, why in RULES:
        for lib in sorted(group(repo, libs, who)):
            deps = closure(links, lib)
            bad = deps if forbidden == "*" else deps & group(repo, libs, forbidden)
            for dep in sorted(bad):
                if (lib, dep) not in allowed:
                    errors.append(f"{lib} links {dep}: {why}")
    for lib, folder in sorted(libs.items()):
        reach = closure(links, lib) | {lib}
        for src in sorted(list(folder.glob("**/*.cpp")) + list(folder.glob("**/*.h"))):
            if "generated" in src.parts or owner_of(src, libs, programs) != lib:
                continue
            for inc in INCLUDE_RE.findall(src.read_text(errors="replace")):
                owner = publishes.get(inc)
                if owner is None:
                    errors.append(f"{src.relative_to(repo)}: includes {inc}/..., which no "
                                  "library publishes")
                elif owner not in reach and (lib, owner) not in allowed:
                    errors.append(f"{src.relative_to(repo)}: includes {inc}/... of {owner}, "
                                  f"which {lib} does not link")
    for lib, dep, why in ALLOWED:
        print(f"allowed for now: {lib} -> {dep} ({why})")
    if errors:
        print("\n".join(errors))
        print(f"layering: {len(errors)} violation(s)")
        return 1
    print(f"layering: {len(libs)} libraries, {len(RULES)} rules, includes checked: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
