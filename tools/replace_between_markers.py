#!/usr/bin/env python3
"""Writes a generated table into a docs file, between its two markers.

The markers are HTML comments, so they do not show in the rendered page:
    <!-- begin NAME -->
    ...generated text, replaced on every run...
    <!-- end NAME -->
Everything outside them is left byte for byte. A file without both markers, or with them twice,
is an error: a generator never appends or guesses where its table goes.

Usage: tools/replace_between_markers.py FILE NAME < TEXT
       (or from Python: replace_between_markers(path, name, text))
"""
import sys


def replace_between_markers(path, name, text):
    begin, end = f"<!-- begin {name} -->", f"<!-- end {name} -->"
    with open(path, encoding="utf-8") as f:
        doc = f.read()
    if doc.count(begin) != 1 or doc.count(end) != 1:
        raise SystemExit(f"{path}: needs exactly one '{begin}' and one '{end}'")
    i, j = doc.index(begin) + len(begin), doc.index(end)
    if j < i:
        raise SystemExit(f"{path}: '{end}' comes before '{begin}'")
    with open(path, "w", encoding="utf-8") as f:
        f.write(doc[:i] + "\n" + text.strip("\n") + "\n" + doc[j:])


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    replace_between_markers(sys.argv[1], sys.argv[2], sys.stdin.read())
