#!/usr/bin/env python3
"""Fails when README or docs/ break their promises to a reader.

- README.md has at most 220 lines (issue 26: a page a newcomer reads in five minutes).
- Every relative link in README.md, docs/*.md and the top folders' README.md files names a file
  that exists, and an anchor (#...) names a heading of that file (GitHub's heading ids).
- Every generated table's markers (tools/replace_between_markers.py) are there, once each, so
  that its generator has a place to write.

Usage: tools/check_docs.py [ROOT]   (exit 1 with one line per fault)
       tools/check_docs.py --self-test   (proves each check catches its fault)
"""
import argparse
import glob
import os
import re
import sys
import tempfile

README_MAX_LINES = 220
# docs file -> the tables its generators write (tools/*_table.*, bench/tables.sh).
GENERATED = {
    "docs/validation.md": ["validation_table", "support_table", "uncertainty_table"],
    "docs/study.md": ["stiffness_table"],
    "docs/performance.md": ["bench_tables"],
    "docs/plantarflexor_peak.md": ["peak_parts", "peak_cutoffs"],
    "docs/stride_edges.md": ["stride_edge_rates", "trailing_cop_plates"],
}
LINK = re.compile(r"\]\(([^)\s]+)\)")
FENCE = re.compile(r"```.*?```", re.S)


def heading_id(text):
    """GitHub's id for a heading: lower case, punctuation dropped, spaces to hyphens."""
    return re.sub(r"[^\w\- ]", "", text.strip().lower()).replace(" ", "-")


def heading_ids(path):
    with open(path, encoding="utf-8") as f:
        text = FENCE.sub("", f.read())
    return {heading_id(m.group(1)) for m in re.finditer(r"^#+\s+(.*)$", text, re.M)}


def link_faults(root, path):
    with open(os.path.join(root, path), encoding="utf-8") as f:
        text = FENCE.sub("", f.read())
    faults = []
    for link in LINK.findall(text):
        if re.match(r"^[a-z]+:", link):
            continue  # http:, https:, mailto:
        target, _, anchor = link.partition("#")
        full = os.path.normpath(os.path.join(root, os.path.dirname(path), target)) if target \
            else os.path.join(root, path)
        if not os.path.exists(full):
            faults.append(f"{path}: link to {link}: no such file")
        elif anchor and full.endswith(".md") and anchor not in heading_ids(full):
            faults.append(f"{path}: link to {link}: no such heading")
    return faults


def check(root):
    faults = []
    readme = os.path.join(root, "README.md")
    with open(readme, encoding="utf-8") as f:
        lines = len(f.read().splitlines())
    if lines > README_MAX_LINES:
        faults.append(f"README.md: {lines} lines, more than {README_MAX_LINES}")
    pages = ["README.md"] + sorted(os.path.relpath(p, root) for p in
                                   glob.glob(os.path.join(root, "docs", "*.md")) +
                                   glob.glob(os.path.join(root, "*", "README.md")))
    for page in pages:
        faults += link_faults(root, page)
    for page, names in GENERATED.items():
        path = os.path.join(root, page)
        text = open(path, encoding="utf-8").read() if os.path.exists(path) else ""
        for name in names:
            for marker in (f"<!-- begin {name} -->", f"<!-- end {name} -->"):
                if text.count(marker) != 1:
                    faults.append(f"{page}: '{marker}' {text.count(marker)} times, not once")
    return faults, len(pages)


def self_test():
    def tree(files):
        root = tempfile.mkdtemp()
        for path, text in files.items():
            os.makedirs(os.path.join(root, os.path.dirname(path) or "."), exist_ok=True)
            with open(os.path.join(root, path), "w", encoding="utf-8") as f:
                f.write(text)
        return root

    marked = {page: "".join(f"<!-- begin {n} -->\n<!-- end {n} -->\n" for n in names)
              for page, names in GENERATED.items()}
    good = dict(marked, **{"README.md": "[a](docs/a.md#the-tables-heading)\n",
                           "docs/a.md": "# The table's heading\n"})
    assert check(tree(good))[0] == [], check(tree(good))
    cases = {
        "more than": dict(good, **{"README.md": "line\n" * (README_MAX_LINES + 1)}),
        "no such file": dict(good, **{"README.md": "[a](docs/missing.md)\n"}),
        "no such heading": dict(good, **{"README.md": "[a](docs/a.md#elsewhere)\n"}),
        "not once": dict(good, **{"docs/study.md": ""}),
    }
    for fault, files in cases.items():
        found = check(tree(files))[0]
        assert any(fault in f for f in found), (fault, found)
    print("self-test: a long README, a missing file, a missing heading and a missing marker are "
          "each caught; a clean tree passes")


def main():
    parser = argparse.ArgumentParser(description="README and docs/ against their promises.")
    parser.add_argument("root", nargs="?", default=os.path.join(os.path.dirname(__file__), ".."))
    parser.add_argument("--self-test", action="store_true", help="prove each check catches its fault")
    args = parser.parse_args()
    if args.self_test:
        self_test()
        return 0
    faults, pages = check(os.path.abspath(args.root))
    print("\n".join(faults + [f"{pages} pages: {len(faults)} faults"]))
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main())
