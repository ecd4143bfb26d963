#!/usr/bin/env python3
"""Fails on an include that points up or sideways across the layers (docs/architecture.md):

  core/:   physics < model < {engine, scene, io, analysis} < driver   (geometry beside physics)
  caselib/ may include core; server/ caselib and core; client/ caselib and core; core includes neither.

Each part may include only itself and what LAYERS allows it; the table itself must be acyclic.
Prints every offending line (file:line: include) and exits 1, or says what it checked.
  tools/check_layers.py [REPO_ROOT]
"""
import os
import re
import sys

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
# part -> the parts it may include ("sph/<part>/..." for core's parts and for caselib and server)
LAYERS = {
    "physics": {"geometry"},
    "geometry": set(),
    "model": {"physics", "geometry"},
    "engine": {"model", "physics", "geometry"},
    "scene": {"model", "physics", "geometry"},
    "io": {"model", "physics"},
    "analysis": {"model", "physics", "geometry"},
    "driver": {"engine", "scene", "io", "analysis", "model", "physics", "geometry"},
}
CORE = set(LAYERS)
OUTER = {  # a top-level folder -> the include parts it may use
    "caselib": CORE | {"caselib", "v1"},
    "server": CORE | {"caselib", "server", "v1"},
    "client": CORE | {"caselib", "client", "v1"},
}


def acyclic(graph):
    state = {}

    def visit(n):
        if state.get(n) == 1:
            return False
        if state.get(n) == 2:
            return True
        state[n] = 1
        ok = all(visit(m) for m in graph.get(n, ()))
        state[n] = 2
        return ok

    return all(visit(n) for n in graph)


include = re.compile(r'^\s*#\s*include\s+"sph/([a-z_0-9]+)/')
bad, files = [], 0
if not acyclic(LAYERS):
    bad.append("tools/check_layers.py: LAYERS has a cycle")


def scan(path, allowed):
    global files
    files += 1
    for n, line in enumerate(open(path, errors="replace"), 1):
        m = include.match(line)
        if m and m.group(1) not in allowed:
            bad.append(f"{os.path.relpath(path, root)}:{n}: {line.strip()}")


for top in ("core", "caselib", "server", "client"):
    for dirpath, dirs, names in os.walk(os.path.join(root, top)):
        dirs[:] = [d for d in dirs if d not in ("node_modules", "python")]
        rel = os.path.relpath(dirpath, os.path.join(root, top)).split(os.sep)
        if top == "core":
            # core/include/sph/<part>/... and core/src/<part>/...
            part = rel[2] if rel[:2] == ["include", "sph"] and len(rel) > 2 else rel[1] if rel[0] == "src" and len(rel) > 1 else None
            if part is None:
                continue
            if part not in LAYERS:
                bad.append(f"{os.path.relpath(dirpath, root)}: core/{part} is in no layer of tools/check_layers.py")
                continue
            allowed = LAYERS[part] | {part}
        else:
            allowed = OUTER[top]
        for name in names:
            if name.endswith((".hpp", ".cpp", ".cuh", ".cu", ".h")):
                scan(os.path.join(dirpath, name), allowed)

if bad:
    print("includes across the layers (docs/architecture.md):")
    print("\n".join(bad))
    sys.exit(1)
print(f"layers hold: {files} files of core/, caselib/, server/ and client/")
