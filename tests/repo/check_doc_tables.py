#!/usr/bin/env python3
"""Markdown table check: every row of every table has as many cells as its header row.

GitHub-flavoured markdown splits a table row at every unescaped `|`, inside code spans too, then
drops the cells beyond the header's count and pads missing ones: a row with an unescaped `|` in
its text (an absolute value |v_x|, a norm ||x||) or two rows run together by a merge renders with
its figures shifted or silently cut. For every .md file under --root (build trees and .git
skipped) it reports FILE:LINE: expected N cells, found M, and exits 1 if there is any.

--self-test runs the check on generated files with known defects and checks that it finds exactly
those (so the check cannot pass because its parsing broke).
"""
import argparse
import os
import re
import sys
import tempfile

DELIMITER = re.compile(r"^\s*\|?\s*:?-+:?\s*(\|\s*:?-+:?\s*)*\|?\s*$")  # |---|:--:|


def cells(row):
    """Number of cells of a table row: unescaped pipes split (GFM), outer pipes optional."""
    s = row.strip()
    s = re.sub(r"\\\|", "", s)  # an escaped pipe is cell text
    if s.startswith("|"):
        s = s[1:]
    if s.endswith("|"):
        s = s[:-1]
    return s.count("|") + 1


def check_text(text):
    """[(line number, expected, found)] for the rows whose cell count differs from the header's."""
    lines = text.split("\n")
    bad = []
    in_fence = False
    i = 0
    while i < len(lines):
        if lines[i].lstrip().startswith("```"):
            in_fence = not in_fence
            i += 1
            continue
        if (not in_fence and "|" in lines[i] and i + 1 < len(lines) and "-" in lines[i + 1]
                and DELIMITER.match(lines[i + 1])):
            n = cells(lines[i])
            if cells(lines[i + 1]) != n:
                bad.append((i + 2, n, cells(lines[i + 1])))
            j = i + 2
            while j < len(lines) and lines[j].strip() and "|" in lines[j]:
                if cells(lines[j]) != n:
                    bad.append((j + 1, n, cells(lines[j])))
                j += 1
            i = j
            continue
        i += 1
    return bad


def check_tree(root):
    problems = []
    for d, dirs, files in os.walk(root):
        dirs[:] = sorted(x for x in dirs if x != ".git" and not x.startswith("build"))
        for f in sorted(files):
            if f.endswith(".md"):
                path = os.path.join(d, f)
                with open(path, encoding="utf-8") as fh:
                    for line, n, m in check_text(fh.read()):
                        problems.append("%s:%d: expected %d cells (the header's), found %d"
                                        % (os.path.relpath(path, root), line, n, m))
    return problems


def self_test():
    good = "| a | b |\n|---|---|\n| 1 | `x \\| y` |\n| 2 | 3 |\n\ntext | not a table\n"
    defects = ("| a | b |\n|---|---|\n| 1 | |v_x| |\n| ok | ok |\n"  # line 3: 4 cells
               "\n| h | i | j |\n|---|---|---|\n| 1 | 2 | 3 | 4 | 5 | 6 |\n"  # line 8: two rows run together
               "\n```\n| a | b |\n|---|---|\n| 1 | 2 | 3 |\n```\n")  # in a fence: not a table
    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, "good.md"), "w", encoding="utf-8") as fh:
            fh.write(good)
        with open(os.path.join(tmp, "bad.md"), "w", encoding="utf-8") as fh:
            fh.write(defects)
        os.makedirs(os.path.join(tmp, "build"))
        with open(os.path.join(tmp, "build", "skipped.md"), "w", encoding="utf-8") as fh:
            fh.write(defects)
        found = check_tree(tmp)
    expected = ["bad.md:3: expected 2 cells (the header's), found 4",
                "bad.md:8: expected 3 cells (the header's), found 6"]
    if found != expected:
        print("self-test failed: found %r, expected %r" % (found, expected))
        return 1
    print("self-test passed")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", help="repository root")
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    if a.self_test:
        return self_test()
    if not a.root:
        ap.error("--root is required")
    problems = check_tree(a.root)
    for p in problems:
        print(p)
    print("%d table rows with a wrong cell count" % len(problems))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
