#!/usr/bin/env python3
"""Lists the existing files a new analysis would have to edit (issue #23 item 2) and fails unless they are the ones
modules/cli/README.md's "Adding an analysis" names, at most 3.

A file must be edited for a new analysis when it keeps a list of the analyses by hand: the registered analyses (or
the analysis modules) named together within a few lines, as identifiers, strings or words. The registry's list
(modules/cli/include/dtes/cli/analysis_list.hpp) is where they are named; each analysis's own files (its module
modules/NAME/, its tests tests/NAME/, its descriptor modules/cli/src/analyses/NAME.cpp) may name it freely. Test
sources are not read (a test of the starter mission may well check every section it has); build files are.
A self-test runs first: on small trees with and without such a list, the check must pass and fail as it should.
Usage: check_adding_an_analysis.py [SOURCE_DIR]   (exit 1 and the offending lines when it fails)
"""
import contextlib
import io
import os
import pathlib
import shutil
import tempfile
import re
import sys

WINDOW = 8  # lines: a list one name a line (struct members, add_subdirectory calls) fits in it
ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2])
LIST = "modules/cli/include/dtes/cli/analysis_list.hpp"
README = "modules/cli/README.md"


def registered_analyses():
    text = (ROOT / LIST).read_text()
    names = re.findall(r"^\s*ENTRY\((\w+),", text, re.M)
    if len(names) < 2:
        sys.exit(f"{LIST}: expected the ENTRY(NAME, ...) lines of the analyses, found {names}")
    return names


def documented_files():
    text = (ROOT / README).read_text()
    m = re.search(r"^## Adding an analysis\n(.*?)(?=^## |\Z)", text, re.M | re.S)
    if not m:
        sys.exit(f'{README}: no "## Adding an analysis" section')
    # The existing files it says to edit: the numbered list's backticked paths that exist.
    files = []
    for line in m.group(1).splitlines():
        if re.match(r"^\d+\. ", line):
            files += [p for p in re.findall(r"`([\w./-]+)`", line) if (ROOT / p).is_file()]
    return sorted(set(files))


def scanned_files():
    skipped = ("reports", "docs", "mission_configs", "examples")  # data and prose; build trees: build*/
    for top, dirs, files in os.walk(ROOT):
        rel_top = pathlib.Path(top).relative_to(ROOT).as_posix()
        dirs[:] = sorted(d for d in dirs if not d.startswith((".", "build", "__pycache__")) and
                         not (rel_top == "." and d in skipped))
        for name in sorted(files):
            p = pathlib.Path(top) / name
            rel = p.relative_to(ROOT).as_posix()
            build_file = name == "CMakeLists.txt" or p.suffix == ".cmake"
            code = p.suffix in (".cpp", ".hpp", ".h", ".py") or (rel.startswith("scripts/") and p.suffix == "")
            if "tests" in rel.split("/")[:-1] and not build_file:
                continue  # test sources: see the docstring
            if build_file or code:
                yield rel, p


def own_file(rel, analysis_modules, analyses):
    parts = rel.split("/")
    if len(parts) > 2 and parts[0] in ("modules", "tests") and parts[1] in analysis_modules:
        return True
    return any(rel == f"modules/cli/src/analyses/{a}.cpp" for a in analyses)


def name_pattern(name):
    """The name as a word or a part of an identifier (Analysis::lifetime, lifetime_descriptor, dtes_lifetime)."""
    return rf"(?<![A-Za-z0-9]){re.escape(name)}(?![A-Za-z0-9])"


def hand_kept_lists(path, groups):
    """(line number, text) of each place naming every name of one of `groups` within WINDOW lines."""
    # A mission's JSON pointers ("/debris/flux", "/lifetime/atmosphere") name fields of its sections, not the
    # analyses: dropped before matching (a path such as modules/debris stays).
    lines = [re.sub(r"(?<![\w./~-])/[\w/~.-]+", " ", line) for line in path.read_text(errors="replace").splitlines()]
    hits = []
    for i in range(len(lines)):
        window = "\n".join(lines[i:i + WINDOW])
        for group in groups:
            if all(re.search(name_pattern(n), window) for n in group) and \
                    any(re.search(name_pattern(n), lines[i]) for n in group):
                if not hits or hits[-1][0] < i + 1 - WINDOW:
                    hits.append((i + 1, lines[i].strip()))
    return hits


def check():
    analyses = registered_analyses()
    modules = [a for a in analyses if (ROOT / "modules" / a / "CMakeLists.txt").is_file()]
    groups = [analyses, modules]
    allowed = set(documented_files())
    ok = True
    if len(allowed) > 3 or LIST not in allowed:
        print(f'{README} "Adding an analysis": expected at most 3 existing files including {LIST}, '
              f"got {sorted(allowed)}")
        ok = False
    needing_edits = {}
    for rel, p in scanned_files():
        if rel == LIST or own_file(rel, modules, analyses):
            continue
        if hits := hand_kept_lists(p, groups):
            needing_edits[rel] = hits
    undocumented = {f: h for f, h in needing_edits.items() if f not in allowed}
    for f, hits in undocumented.items():
        for line, text in hits:
            print(f"{f}:{line}: a hand-kept list of the analyses ({', '.join(analyses)}): {text}")
    if undocumented:
        ok = False
    print(f"analyses {', '.join(analyses)}; existing files a new one edits: {sorted(allowed | set(needing_edits))}"
          f" ({len(allowed | set(needing_edits))})")
    return 0 if ok else 1


def self_test():
    """The check fails where it should: a tree of the list, the README and the module folders alone passes; with one
    hand-kept list added (an enum of the analyses, a CMake loop over the modules, members one a line) it fails; a
    mission's JSON pointers to every section are not a list."""
    global ROOT
    source = ROOT
    names = re.findall(r"^\s*ENTRY\((\w+),", (source / LIST).read_text(), re.M)
    modules = [n for n in names if (source / "modules" / n / "CMakeLists.txt").is_file()]
    cases = [(None, 0),
             (("modules/cli/src/kinds.hpp", f"enum class Kind {{ {', '.join(names)} }};\n"), 1),
             (("tests/CMakeLists.txt", f"foreach(m {' '.join(modules)})\n"), 1),
             (("modules/cli/src/members.hpp", "".join(f"  std::optional<int> {n};\n" for n in names)), 1),
             (("modules/cli/src/notes.cpp", ", ".join(f'"/{n}/x: y"' for n in names) + "\n"), 0)]
    failures = []
    for case, expected in cases:
        with tempfile.TemporaryDirectory() as tmp:
            root = pathlib.Path(tmp)
            for rel in [LIST, README] + [f"modules/{m}/CMakeLists.txt" for m in modules]:
                (root / rel).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy(source / rel, root / rel)
            if case:
                (root / case[0]).parent.mkdir(parents=True, exist_ok=True)
                (root / case[0]).write_text(case[1])
            ROOT = root
            with contextlib.redirect_stdout(io.StringIO()):
                got = check()
            if got != expected:
                failures.append(f"self-test: {case[0] if case else 'the bare tree'}: exit {got}, expected {expected}")
    ROOT = source
    for f in failures:
        print(f)
    return not failures


if __name__ == "__main__":
    sys.exit(check() if self_test() else 1)
