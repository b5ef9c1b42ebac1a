#!/usr/bin/env python3
"""Fails on an include that goes up a layer or on an include cycle.

The layers, lowest first: core (physics), analysis (types, pipeline), formats (file readers and
writers), validation (recordings and table derivation), api (JSON mapping), server, cli. A file
may include its own folder and any folder below it; core includes only core. Tests, tools and
benchmarks sit outside the layers.

Usage: tools/check_layers.py [ROOT]   (exit 1 with one line per violation)
       tools/check_layers.py --self-test   (proves the check catches both faults)
"""
import os
import re
import sys
import tempfile

LAYERS = ["core", "analysis", "formats", "validation", "api", "server", "cli"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.MULTILINE)


def source_files(root):
    for layer in LAYERS:
        folder = os.path.join(root, layer)
        for dirpath, _, names in os.walk(folder):
            for name in names:
                if name.endswith((".hpp", ".cpp", ".h")):
                    yield os.path.relpath(os.path.join(dirpath, name), root)


def resolve(root, including, spelled):
    """The repository path an include names, as the compiler finds it: beside the including
    file first, then from the root, then from core/ (the build's include directories)."""
    for base in (os.path.dirname(including), "", "core"):
        path = os.path.normpath(os.path.join(base, spelled))
        if os.path.isfile(os.path.join(root, path)):
            return path
    return None  # a generated header or a system one written with quotes


def layer_of(path):
    top = path.split(os.sep)[0]
    return top if top in LAYERS else None


def include_graph(root):
    graph = {}
    for path in source_files(root):
        with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
            text = f.read()
        targets = [resolve(root, path, s) for s in INCLUDE.findall(text)]
        graph[path] = [t for t in targets if t is not None]
    return graph


def upward_includes(graph):
    faults = []
    for path, targets in graph.items():
        own = LAYERS.index(layer_of(path))
        for target in targets:
            layer = layer_of(target)
            if layer is not None and LAYERS.index(layer) > own:
                faults.append(f"{path} includes {target}: {layer}/ is above {layer_of(path)}/")
    return faults


def include_cycles(graph):
    """Every cycle's first closing edge found by a depth-first walk (iterative: deep chains)."""
    state, faults = {}, []
    for start in sorted(graph):
        if state.get(start):
            continue
        stack = [(start, iter(graph.get(start, [])))]
        state[start], trail = 1, [start]
        while stack:
            node, children = stack[-1]
            child = next(children, None)
            if child is None:
                stack.pop()
                trail.pop()
                state[node] = 2
            elif state.get(child) == 1:
                cycle = trail[trail.index(child):] + [child]
                faults.append("include cycle: " + " -> ".join(cycle))
            elif not state.get(child):
                state[child] = 1
                trail.append(child)
                stack.append((child, iter(graph.get(child, []))))
    return faults


def check(root):
    graph = include_graph(root)
    return upward_includes(graph) + include_cycles(graph), len(graph)


def self_test():
    def tree(files):
        root = tempfile.mkdtemp()
        for path, text in files.items():
            os.makedirs(os.path.join(root, os.path.dirname(path)), exist_ok=True)
            with open(os.path.join(root, path), "w") as f:
                f.write(text)
        return root

    clean = tree({"core/a.hpp": "", "analysis/b.hpp": '#include "core/a.hpp"\n'})
    upward = tree({"core/a.hpp": '#include "analysis/b.hpp"\n', "analysis/b.hpp": ""})
    cycle = tree({"formats/x.hpp": '#include "y.hpp"\n', "formats/y.hpp": '#include "x.hpp"\n'})
    assert check(clean)[0] == [], check(clean)
    assert any("above" in f for f in check(upward)[0]), check(upward)
    assert any("cycle" in f for f in check(cycle)[0]), check(cycle)
    print("self-test: an upward include and a cycle are both caught; a clean tree passes")


def main():
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        return 0
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    faults, count = check(os.path.abspath(root))
    for fault in faults:
        print(fault)
    print(f"{count} files in {len(LAYERS)} layers: {len(faults)} faults")
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main())
