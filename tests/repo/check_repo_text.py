#!/usr/bin/env python3
"""apply_spec_map: skip (this file names the patterns it looks for)

Repository text check: a clone alone must answer every reference in the user-facing text.

For every file in the scope (paths relative to --root; a directory means its text files) it
reports, as FILE:LINE: message, and exits 1 if there is any:
  * a reference to a repository file or directory that does not exist: markdown links, paths
    that start with a top-level directory of the repository (docs/..., data/..., tests/...), and
    bare source file names (jourdain.cpp, tyre.hpp) that match no file anywhere in the tree;
  * a citation of something a clone does not contain: "spec N", "spec section N", MODEL_SPEC,
    "../shared", "issue N" / "issue #N".

--self-test runs the checker on a small generated tree with known defects and checks that it
finds exactly those (so the check cannot silently pass because its patterns broke).
"""
import argparse
import fnmatch
import os
import re
import sys
import tempfile

TEXT_EXT = (".md", ".toml", ".txt", ".cff", ".json", ".csv", ".cmake", ".in")
SKIP_DIRS = {".git", "__pycache__"}
MAX_BYTES = 200_000  # large data logs hold numbers, not references
TOP_DIRS = ("estimator", "reference_sim", "bridge", "tests", "bench", "docs", "data", "scripts",
            "scenarios", "tools", "cmake", "python", ".ci")
SRC_EXT = ("cpp", "hpp", "py", "sh", "cmake")

CITATION = [
    (re.compile(r"(?<![\w/])[Ss][Pp][Ee][Cc](?:ification)?(?:\s+(?:section|sec\.))?\s+\d"), "cites the specification"),
    (re.compile(r"MODEL_SPEC"), "cites MODEL_SPEC"),
    (re.compile(r"\.\./shared\b"), "refers to ../shared"),
    (re.compile(r"\b[Ii]ssues?\s*#?\d+"), "cites an issue number"),
]
LINK = re.compile(r"\]\(([^)\s]+)\)")
PATH = re.compile(r"(?<![\w/.\-])((?:%s)/[\w./*+\-]*(?:\{[\w,.]*\}[\w./*+\-]*)*)"
                  % "|".join(re.escape(d) for d in TOP_DIRS))
BRACE = re.compile(r"\{([\w,.]*)\}")
BARE = re.compile(r"(?<![\w/.\-*}])([\w\-]+\.(?:%s))\b(?![/\w])" % "|".join(SRC_EXT))
TRIM_AT_FILE = re.compile(r"^(.*?\.(?:cpp|hpp|h|md|toml|py|sh|txt|json|csv|cmake|cff))/.*$")


def build_index(root):
    names, paths = set(), set()
    for d, dirs, files in os.walk(root):
        dirs[:] = [x for x in dirs if x not in SKIP_DIRS and not x.startswith("build")]
        rel = os.path.relpath(d, root)
        if rel != ".":
            paths.add(rel.replace(os.sep, "/"))
        for f in files:
            names.add(f)
            paths.add(os.path.normpath(os.path.join(rel, f)).replace(os.sep, "/"))
    return names, paths


def exists(path, paths):
    """True if the path (a glob, or a {a,b} brace list) names something in the tree. A short form
    DIR/NAME is accepted when NAME exists below DIR (docs write bridge/runs/truth_log.hpp for
    bridge/runs/include/moto/runs/truth_log.hpp)."""
    m = BRACE.search(path)
    if m:
        return all(exists(path[:m.start()] + alt + path[m.end():], paths) for alt in m.group(1).split(","))
    path = os.path.normpath(path.rstrip("/")).replace(os.sep, "/")
    if any(c in path for c in "*?["):
        return any(fnmatch.fnmatch(p, path) for p in paths)
    if path in paths:
        return True
    d, name = os.path.split(path)
    return "." in name and any(p.startswith(d + "/") and p.endswith("/" + name) for p in paths)


def scope_files(root, scope):
    out = []
    for entry in scope:
        full = os.path.join(root, entry)
        if os.path.isdir(full):
            for d, dirs, files in os.walk(full):
                dirs[:] = sorted(x for x in dirs if x not in SKIP_DIRS)
                for f in sorted(files):
                    p = os.path.join(d, f)
                    if f.endswith(TEXT_EXT) and os.path.getsize(p) <= MAX_BYTES:
                        out.append(p)
        elif os.path.isfile(full):
            out.append(full)
        else:
            out.append(None)
            print("%s: scope entry does not exist" % entry)
    return out


def check_line(rel, n, line, names, paths, problems):
    for rx, what in CITATION:
        m = rx.search(line)
        if m:
            problems.append("%s:%d: %s: %s" % (rel, n, what, line.strip()[:120]))
    here = os.path.dirname(rel)
    for m in LINK.finditer(line):
        target = m.group(1).split("#")[0]
        if not target or re.match(r"^[a-z]+:", target):
            continue
        if not exists(os.path.join(here, target), paths) and not exists(target, paths):
            problems.append("%s:%d: link to a missing file: %s" % (rel, n, target))
    for m in PATH.finditer(line):
        p = m.group(1).rstrip(".,;:")
        if "<" in p or "DIR" in p or p.endswith("/...") or p.count("/") == 0:
            continue
        p = TRIM_AT_FILE.sub(r"\1", p)
        if not exists(p, paths) and not exists(os.path.join(here, p), paths):
            problems.append("%s:%d: missing repository path: %s" % (rel, n, p))
    for m in BARE.finditer(line):
        if m.group(1) not in names:
            problems.append("%s:%d: no file of this name in the repository: %s" % (rel, n, m.group(1)))


def run(root, scope):
    names, paths = build_index(root)
    problems = []
    for full in scope_files(root, scope):
        if full is None:
            problems.append("scope entry missing")
            continue
        rel = os.path.relpath(full, root).replace(os.sep, "/")
        try:
            with open(full, encoding="utf-8") as f:
                lines = f.read().split("\n")
        except UnicodeDecodeError:
            continue
        for n, line in enumerate(lines, 1):
            check_line(rel, n, line, names, paths, problems)
    return problems


def self_test():
    with tempfile.TemporaryDirectory() as t:
        os.makedirs(os.path.join(t, "docs"))
        os.makedirs(os.path.join(t, "estimator", "src"))
        for name in ("tyre.cpp", "kin.cpp"):
            open(os.path.join(t, "estimator", "src", name), "w").close()
        with open(os.path.join(t, "docs", "a.md"), "w") as f:
            f.write("ok: [b](b.md), `estimator/src/tyre.cpp`, tyre.cpp, estimator/src/*.cpp, "
                    "docs/a.md sec. 2, spectral, specific force, https://x.org/y.md, "
                    "estimator/tyre.cpp, `estimator/src/{tyre,kin}.cpp`, *_test.cpp\n"
                    "bad link [c](c.md)\n"
                    "bad path estimator/src/gone.cpp.\n"
                    "bad name missing.hpp\n"
                    "bad cite (" + "spec" + " 5.4) and MODEL" + "_SPEC and " + "issue" + " 6\n")
        open(os.path.join(t, "docs", "b.md"), "w").close()
        got = run(t, ["docs"])
    want_lines = {2: 1, 3: 1, 4: 1, 5: 3}
    by_line = {}
    for p in got:
        by_line[int(p.split(":")[1])] = by_line.get(int(p.split(":")[1]), 0) + 1
    if by_line != want_lines:
        print("self-test FAILED; got:\n  " + "\n  ".join(got))
        return 1
    print("self-test passed (%d defects found, as planted)" % len(got))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", default=".")
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("scope", nargs="*", help="files or directories relative to --root")
    a = ap.parse_args()
    if a.self_test:
        return self_test()
    problems = run(os.path.abspath(a.root), a.scope)
    for p in problems:
        print(p)
    print("%d problem(s) in %d scope entr%s" % (len(problems), len(a.scope), "y" if len(a.scope) == 1 else "ies"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
