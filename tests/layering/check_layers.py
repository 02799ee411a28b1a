#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The layering of libcommon: core reaches no area, and an area reaches only core.

An area is a folder of libcommon/ other than core (activity, anatomy, emg, geometry, ...). Every
C++ file under libcommon/<area>/ may include core's headers (mumodel/<name>.hpp) and its own
(mumodel/<area>/...), never another area's (mumodel/<other>/...); core's files include no area's.
Every target_link_libraries() in libcommon/<area>/**/CMakeLists.txt may name core's targets
(mumodel_core, mumodel_core_objects, mumodel_core_mpi) and its own (mumodel_<area>...), never
another area's; core's name none. Where two areas must meet (a tool, a test), the caller passes
one's function to the other.

    check_layers.py --source REPO        exit 0 when all is well, 1 listing file:line: problem
"""
import argparse
import os
import re
import sys

CXX_EXT = {".cpp", ".hpp", ".h", ".cc"}
INCLUDE_RE = re.compile(r'^\s*#\s*include\s*["<]mumodel/([A-Za-z0-9_]+)/')
LINK_RE = re.compile(r"\btarget_link_libraries\s*\(([^)]*)\)", re.DOTALL)
TARGET_RE = re.compile(r"\bmumodel_([A-Za-z0-9_]+)")


def owner(name, layers):
    """The layer a target mumodel_<name> belongs to (its longest layer-name prefix), or None."""
    best = None
    for layer in layers:
        if (name == layer or name.startswith(layer + "_")) and (best is None or len(layer) > len(best)):
            best = layer
    return best


def allowed(layer, other):
    return other == layer or other == "core"


def check_cxx(path, rel, layer, areas):
    problems = []
    with open(path, encoding="utf-8", errors="replace") as f:
        for n, line in enumerate(f, 1):
            m = INCLUDE_RE.match(line)
            if m and m.group(1) in areas and not allowed(layer, m.group(1)):
                problems.append(f"{rel}:{n}: {layer} includes area {m.group(1)}'s header "
                                f"mumodel/{m.group(1)}/")
    return problems


def check_cmake(path, rel, layer, layers):
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    # Comments may name any target: blank them, keeping the line count.
    code = re.sub(r"#[^\n]*", "", text)
    problems = []
    for call in LINK_RE.finditer(code):
        for t in TARGET_RE.finditer(call.group(1)):
            other = owner(t.group(1), layers)
            if other is not None and not allowed(layer, other):
                n = code.count("\n", 0, call.start(1) + t.start()) + 1
                problems.append(f"{rel}:{n}: {layer} links area {other}'s target mumodel_{t.group(1)}")
    return problems


def check(src):
    lib = os.path.join(src, "libcommon")
    layers = sorted(d for d in os.listdir(lib) if os.path.isdir(os.path.join(lib, d)))
    if "core" not in layers:
        return [f"libcommon: no core folder (layers found: {', '.join(layers) or 'none'})"]
    areas = set(layers) - {"core"}
    problems = []
    for layer in layers:
        for d, dirs, files in os.walk(os.path.join(lib, layer)):
            dirs.sort()
            for name in sorted(files):
                path = os.path.join(d, name)
                rel = os.path.relpath(path, src)
                if os.path.splitext(name)[1] in CXX_EXT:
                    problems += check_cxx(path, rel, layer, areas)
                elif name == "CMakeLists.txt" or name.endswith(".cmake"):
                    problems += check_cmake(path, rel, layer, layers)
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source", required=True, help="the repository's top folder")
    args = ap.parse_args()
    problems = check(args.source)
    for p in problems:
        print(p)
    if not problems:
        print("check_layers: core reaches no area; every area includes and links only core and itself")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
