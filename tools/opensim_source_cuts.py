"""What the tools/derive_opensim_*.py scripts do to opensim-core's files, in one place: an OpenSim
table's rows cut to a time span (and thinned), its header's counts updated, every value kept as
written; a model's ForceSet (the muscles, which inverse dynamics excludes) and any other elements
named removed, everything else unchanged.
"""
import os
import re
import sys


def cut_rows(src, dst, t0, t1, every=1):
    """The table at src with only its rows from t0 to t1 s (every `every`th of them), written to
    dst. Both header forms are updated: OpenSim 4's nRows=N and the older datarows N / range A B
    (the range then the kept rows' first and last times as written)."""
    with open(src) as f:
        lines = f.read().splitlines()
    end = next(i for i, line in enumerate(lines) if line.strip() == "endheader")
    header, columns, rows = lines[:end], lines[end + 1], lines[end + 2:]
    kept = [r for r in rows if r.strip() and t0 - 1e-9 <= float(r.split()[0]) <= t1 + 1e-9]
    kept = kept[::every]
    out = []
    for line in header:
        if line.startswith("nRows="):
            line = "nRows=%d" % len(kept)
        elif line.startswith("datarows"):
            line = "datarows %d" % len(kept)
        elif line.startswith("range"):
            line = "range %s %s" % (kept[0].split()[0], kept[-1].split()[0])
        out.append(line)
    with open(dst, "w") as f:
        f.write("\n".join(out + [lines[end], columns] + kept) + "\n")


def strip_model(src, dst, tags=()):
    """The .osim at src without its one ForceSet and without every element in tags (with its
    content: <tag> or <tag name="...">; a self-closed <tag /> stays), written to dst."""
    with open(src) as f:
        text = f.read()
    stripped, n = re.subn(r"[ \t]*<ForceSet\b.*?</ForceSet>[ \t]*\n", "", text, flags=re.S)
    if n != 1:
        sys.exit("expected one ForceSet in %s, found %d" % (os.path.basename(src), n))
    for tag in tags:
        stripped = re.sub(r"[ \t]*<%s(\s[^>]*[^/>])?>.*?</%s>[ \t]*\n" % (tag, tag), "", stripped,
                          flags=re.S)
    with open(dst, "w") as f:
        f.write(stripped)
