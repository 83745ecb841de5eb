#!/usr/bin/env python3
"""The layers of src/: an include only goes down.

src/ holds one folder per layer, lowest first (LAYERS).  A file may include
a header of its own folder or of a folder below it, never above.  Between
files there is no include circle, counting a header and its .c file as one
module (a.h and a.c), and so none between folders either.  Prints every
include that climbs and every circle, and exits 1 if there is one.
Usage: layers.py SRCDIR
"""
import os
import re
import sys

LAYERS = ["base", "input", "model", "study", "output", "render", "cli"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def scan(src):
    """Maps each file to its folder and the project headers it includes."""
    where, includes = {}, {}
    for layer in sorted(os.listdir(src)):
        path = os.path.join(src, layer)
        if layer.startswith(".") or not os.path.isdir(path):
            continue
        if layer not in LAYERS:
            sys.exit("layers: src/%s is not a layer (%s)" % (layer, ", ".join(LAYERS)))
        for name in sorted(os.listdir(path)):
            if not name.endswith((".c", ".h")):
                continue
            if name in where:
                sys.exit("layers: %s is in src/%s and src/%s" % (name, where[name], layer))
            where[name] = layer
            with open(os.path.join(path, name), encoding="utf-8") as f:
                includes[name] = [m.group(1) for m in map(INCLUDE.match, f) if m]
    loose = [n for n in os.listdir(src) if n.endswith((".c", ".h"))]
    if loose:
        sys.exit("layers: files outside any layer folder: " + " ".join(sorted(loose)))
    return where, includes


def circles(graph):
    """The strongly connected components of more than one node (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else "src"
    where, includes = scan(src)
    rank = {layer: i for i, layer in enumerate(LAYERS)}
    bad = 0
    modules, folders = {}, {}
    for name, heads in sorted(includes.items()):
        mod = name.rsplit(".", 1)[0]
        for h in heads:
            if h not in where:
                continue  # a generated header (config.h) or a system one
            if rank[where[h]] > rank[where[name]]:
                print("climbs: src/%s/%s includes %s of src/%s" % (where[name], name, h, where[h]))
                bad = 1
            hmod = h.rsplit(".", 1)[0]
            if hmod != mod:
                modules.setdefault(mod, set()).add(hmod)
            if where[h] != where[name]:
                folders.setdefault(where[name], set()).add(where[h])
    for comp in circles(modules):
        print("circle between files: " + " -> ".join(comp))
        bad = 1
    for comp in circles(folders):
        print("circle between folders: " + " -> ".join(comp))
        bad = 1
    print("layers: %d files in %d folders, %d includes%s" % (
        len(where), len(set(where.values())), sum(len(v) for v in includes.values()),
        "" if bad else ", none climbs, no circle"))
    return bad


if __name__ == "__main__":
    sys.exit(main())
