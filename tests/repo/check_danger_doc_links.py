#!/usr/bin/env python3
"""Check of the danger pages' links and section citations (docs/danger.md, the monitor's reference, and
docs/danger_history.md, its history).

It reports, as FILE:LINE: message, and exits 1 if there is any:
  * a markdown link to a section (`[x](danger.md#anchor)`, `[x](danger_history.md#anchor)`, or `(#anchor)`
    inside either page) whose anchor is no heading of that page (GitHub's anchors: lower case, punctuation
    other than '-' and '_' dropped, spaces to '-');
  * a citation of a section by name, anywhere in the tree: `danger.md` or `danger_history.md` followed by a
    quoted name (`docs/danger.md, "Indicators"`, `docs/danger_history.md "A fresh held-out set"`, with a comma,
    colon or parenthesis between, across a comment's line break or a C string's concatenation), and a second
    quoted name right after it (`, "Lowsides"`, or the end of a heading's name: `"Monitor rules chosen on 55
    runs", "on 85 runs"`), must name a heading of that page (whole, without its trailing
    date in parentheses, or before its colon) or a bold paragraph label of it (`**Physical lead bound.**`).

--self-test runs the check on a small generated tree with planted defects and checks that it finds exactly
those, so that it cannot pass because its patterns broke.
"""
import argparse
import os
import re
import sys
import tempfile

PAGES = ("danger.md", "danger_history.md")
TEXT_EXT = (".md", ".toml", ".txt", ".cpp", ".hpp", ".h", ".py", ".cmake", ".json")
SKIP_DIRS = {".git", "__pycache__", "scratch"}
CITE = re.compile(r'(?<![\w/])(?:docs/)?(danger(?:_history)?\.md)(?:[ \t]*[,:(][ \t]*|[ \t]+)(?:\n[ \t]*(?://+|#+|\*+)?[ \t]*)?\\?"')
LINK = re.compile(r"\]\(((?:danger(?:_history)?\.md)?)#([^)\s]+)\)")


def slug(heading):
    s = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return s.replace(" ", "-")


def page_targets(path):
    """(anchors, names) of a page: its heading anchors; its heading names in their cited forms and its bold
    paragraph labels."""
    anchors, names = set(), set()
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = re.match(r"^#+ (.*?)\s*$", line)
            if m:
                h = m.group(1)
                anchors.add(slug(h))
                names.update({h, re.sub(r"\s*\([^()]*\d{4}-\d\d-\d\d[^()]*\)$", "", h), h.split(":")[0].strip()})
            for b in re.finditer(r"^\*\*([^*]{3,200}?)\*\*", line):
                label = b.group(1).rstrip(".: ")
                names.update({label, label.split(" (")[0], label.split(":")[0]})
            b = re.match(r"^\*\*([^*]{3,200})$", line.rstrip("\n"))
            if b:  # a label that runs on to the next line: its name is what comes before its colon
                head = b.group(1).split(":")[0]
                names.update({head.rstrip(". "), head.split(" (")[0].rstrip(". ")})
    return anchors, names


def quoted_name(text, start):
    """The quoted name that starts at text[start] (just after its opening quote), line breaks of comments and
    C string concatenations removed, whitespace collapsed; and the index after its closing quote."""
    m = re.compile(r'\\?"').search(text, start)
    while m and re.match(r'"[ \t]*\n[ \t]*"', text[m.start():m.start() + 200]):  # "abc "\n   "def"
        nxt = text.index('"', m.start() + 1) + 1
        m = re.compile(r'\\?"').search(text, nxt)
    if not m or m.start() - start > 300:
        return None, start
    raw = text[start:m.start()]
    raw = re.sub(r'"[ \t]*\n[ \t]*"', "", raw)
    raw = re.sub(r"\n[ \t]*(?://+|#+|\*+)?", " ", raw)
    return " ".join(raw.split()), m.end()


def check(root):
    docs = os.path.join(root, "docs")
    targets = {p: page_targets(os.path.join(docs, p)) for p in PAGES}
    problems = []
    for d, dirs, files in os.walk(root):
        dirs[:] = sorted(x for x in dirs if x not in SKIP_DIRS and not x.startswith("build"))
        for fn in sorted(files):
            if not (fn.endswith(TEXT_EXT) or fn == "CMakeLists.txt"):
                continue
            path = os.path.join(d, fn)
            rel = os.path.relpath(path, root).replace(os.sep, "/")
            if rel == "tests/repo/check_danger_doc_links.py":
                continue
            try:
                with open(path, encoding="utf-8") as f:
                    text = f.read()
            except (UnicodeDecodeError, OSError):
                continue
            if rel in ("docs/" + p for p in PAGES):
                for m in LINK.finditer(text):
                    page = m.group(1) or fn
                    if m.group(2) not in targets[page][0]:
                        problems.append("%s:%d: link to no heading of %s: #%s"
                                        % (rel, text.count("\n", 0, m.start()) + 1, page, m.group(2)))
            for m in CITE.finditer(text):
                page = m.group(1)
                name, end = quoted_name(text, m.end())
                line = text.count("\n", 0, m.start()) + 1
                checked = 0
                while name is not None and checked < 2:
                    known = targets[page][1]
                    if name not in known and not (checked and any(n.endswith(" " + name) for n in known)):
                        problems.append('%s:%d: cites no section of docs/%s: "%s"' % (rel, line, page, name))
                    checked += 1
                    nxt = re.match(r'[ \t]*,[ \t]*(?:\n[ \t]*(?://+|#+|\*+)?[ \t]*)?\\?"', text[end:end + 40])
                    if not nxt:
                        break
                    name, end = quoted_name(text, end + nxt.end())
    return problems


def self_test():
    with tempfile.TemporaryDirectory() as t:
        os.makedirs(os.path.join(t, "docs"))
        os.makedirs(os.path.join(t, "src"))
        with open(os.path.join(t, "docs", "danger.md"), "w") as f:
            f.write("# Danger\n\n## Indicators\n\n### Physical lead bound\n\n[ok](#indicators), [ok](danger_history.md#a-set-2026-12-16)\n"
                    "[bad](#gone) [bad](danger_history.md#a-set)\n")
        with open(os.path.join(t, "docs", "danger_history.md"), "w") as f:
            f.write("# History\n\n### A set (2026-12-16)\n\n#### Lowsides\n\n**Mended after review.** text\n")
        with open(os.path.join(t, "src", "a.cpp"), "w") as f:
            f.write('// ok (docs/danger.md, "Indicators"), docs/danger_history.md "A set", "Lowsides";\n'
                    '// ok docs/danger_history.md, "A set (2026-12-16)", docs/danger_history.md ("Mended after review")\n'
                    '// ok docs/danger.md, "Physical lead\n// bound"; os << "x docs/danger.md \\"Physical "\n   "lead bound\\")";\n'
                    '// bad docs/danger.md, "A set"; bad docs/danger_history.md, "A set", "Highsides"\n'
                    '// bad docs/danger.md "Figures"\n')
        got = check(t)
    want = {("docs/danger.md", 8): 2, ("src/a.cpp", 6): 2, ("src/a.cpp", 7): 1}
    by = {}
    for p in got:
        f, n = p.split(":")[:2]
        by[(f, int(n))] = by.get((f, int(n)), 0) + 1
    if by != want:
        print("self-test FAILED; got:\n  " + "\n  ".join(got))
        return 1
    print("self-test passed (%d defects found, as planted)" % len(got))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", default=".")
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    if a.self_test:
        return self_test()
    problems = check(os.path.abspath(a.root))
    for p in problems:
        print(p)
    print("%d problem(s)" % len(problems))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
