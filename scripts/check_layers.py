#!/usr/bin/env python3
"""Enforces the include rules of docs/architecture.md: every source file
belongs to one component (by its path), every public header `crp/X.hpp`
belongs to the component whose `include/` folder holds it, and a file may
include only the headers of the components its own component is allowed to
see. Private headers ("x.hpp" in quotes) must come from the same component.

Usage: check_layers.py [ROOT]   (default: the repository holding this script)
Exit status: 0 when every include is allowed, 1 otherwise (one line per
offending include: file:line: component A may not include crp/X.hpp (B)).
"""
import os
import re
import sys

# component -> (path prefixes of its files, components it may include).
# Order matters: the first matching prefix wins (longest prefixes first).
COMPONENTS = [
    ("common",      ["common/"],                   []),
    ("model",       ["instances/model/"],          ["common"]),
    ("mpsat",       ["instances/mpsat/"],          ["common"]),
    ("sequencing",  ["sequencing/"],               ["common", "model"]),
    ("geometry",    ["geometry/"],                 ["common", "model", "sequencing"]),
    ("reduction",   ["reduction/"],                ["common", "model", "mpsat"]),
    # The checkers share no code with what they check: common only.
    ("check",       ["verify/check/"],             ["common"]),
    ("sat",         ["verify/sat/"],               ["common"]),
    ("scene_check", ["verify/scene_check/"],       ["common"]),
    # The reduction verifier composes generator, solvers and checkers.
    ("verify",      ["verify/reduction/"],         ["common", "model", "mpsat", "sequencing", "geometry",
                                                    "reduction", "check", "sat", "scene_check"]),
    ("bench",       ["bench/"],                    ["common", "model", "mpsat", "sequencing", "geometry",
                                                    "reduction", "check", "sat", "scene_check", "verify"]),
    ("cli",         ["cli/"],                      ["common", "model", "mpsat", "sequencing", "geometry",
                                                    "reduction", "check", "sat", "scene_check", "verify",
                                                    "bench"]),
]
SOURCE_EXT = (".cpp", ".hpp", ".h", ".cc")
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def component_of(rel):
    for name, prefixes, _ in COMPONENTS:
        if any(rel.startswith(p) for p in prefixes):
            return name
    return None


def main(argv):
    root = argv[0] if argv else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    allowed = {name: set(deps) | {name} for name, _, deps in COMPONENTS}
    owners = {}  # "crp/x.hpp" -> component
    files = []
    for top, dirs, names in os.walk(root):
        dirs[:] = [d for d in dirs if d not in (".git", "build", "tests", "docs", "scripts")
                   and not d.startswith("build")]
        for f in names:
            if f.endswith(SOURCE_EXT):
                rel = os.path.relpath(os.path.join(top, f), root).replace(os.sep, "/")
                files.append(rel)
                m = re.search(r"/include/(crp/[^/]+)$", rel)
                if m:
                    owner = component_of(rel)
                    if m.group(1) in owners and owners[m.group(1)] != owner:
                        print(f"{rel}: header {m.group(1)} is also public in {owners[m.group(1)]}")
                        return 1
                    owners[m.group(1)] = owner
    problems = []
    for rel in sorted(files):
        comp = component_of(rel)
        if comp is None:
            problems.append(f"{rel}: belongs to no component of docs/architecture.md")
            continue
        with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as fh:
            for ln, text in enumerate(fh, 1):
                m = INCLUDE.match(text)
                if not m:
                    continue
                kind, name = m.groups()
                if kind == "<" and name.startswith("crp/"):
                    owner = owners.get(name)
                    if owner is None:
                        problems.append(f"{rel}:{ln}: unknown crp header <{name}>")
                    elif owner not in allowed[comp]:
                        problems.append(f"{rel}:{ln}: component {comp} may not include <{name}> ({owner})")
                elif kind == '"':
                    target = os.path.normpath(os.path.join(os.path.dirname(rel), name)).replace(os.sep, "/")
                    if not os.path.exists(os.path.join(root, target)):
                        continue  # found through another include path; checked by the build
                    owner = component_of(target)
                    if owner != comp:
                        problems.append(f'{rel}:{ln}: component {comp} may not include private "{name}" ({owner})')
    for p in problems:
        print(p)
    if not problems:
        print(f"check_layers: {len(files)} files, {len(owners)} public headers, every include allowed")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
