#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""check_paths.py on a small made-up repository: it lists each missing path, broken link and
pointer outside the repository (and only those), and passes once they are mended."""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # the source tree stays clean
sys.path.insert(0, os.path.join(HERE, "..", "support"))
from made_up_tree import checker, write  # noqa: E402

run = checker(os.path.join(HERE, "check_paths.py"))


def main():
    # Not spelt out, so that the real check (and any reader's search) passes over this file.
    outside = "/work" + "/shared"
    planted = "issue" + " 7"
    reading = "REFER" + "ENCE reading"
    with tempfile.TemporaryDirectory() as root:
        write(root, "libcommon/core/src/a.cpp",
              '// Reads docs/here.md and docs/gone.md; see ' + planted + '.\n'
              'const char* s = "docs/in-a-string.md";  // a string literal is code\n'
              '/* block comment naming tools/none/main.cpp */\n')
        write(root, "docs/here.md",
              "[up](../README.md), [there](tools/page.md#x), [gone](tools/missing.md), "
              "[web](https://example.org/tools/x), `bench/bench_<area>.cpp`, `testdata/PATH`,\n"
              "and the notes in " + outside + "/x.\n")
        write(root, "docs/tools/page.md", "Back to [the index](../here.md), as " + reading + " 5 says.\n")
        write(root, "README.md", "See docs/here.md, docs/tools/page.md and pipelines/x/out/r.h5.\n")
        write(root, ".gitignore", "out/\n")
        subprocess.run(["git", "init", "-q", root], check=True)
        subprocess.run(["git", "-C", root, "add", "-A"], check=True)
        code, lines = run(root)
        expected = sorted([
            "docs/here.md:1: broken link: tools/missing.md",
            "docs/here.md:2: points outside the repository: " + outside,
            "docs/tools/page.md:1: cites a reading by the outside note's name (say docs/parameters.md, "
            "reading N): " + reading,
            "libcommon/core/src/a.cpp:1: names an issue number nobody can look up: say the reason: " + planted,
            "libcommon/core/src/a.cpp:1: no such path: docs/gone.md",
            "libcommon/core/src/a.cpp:3: no such path: tools/none/main.cpp",
        ])
        ok = code == 1 and lines == expected
        if not ok:
            print("expected exit 1 with\n  " + "\n  ".join(expected) + f"\ngot exit {code} with\n  " +
                  "\n  ".join(lines))
            return 1
        # Mended, the same tree passes.
        write(root, "libcommon/core/src/a.cpp", "// Reads docs/here.md.\n")
        write(root, "docs/here.md", "[up](../README.md), [there](tools/page.md#x).\n")
        write(root, "docs/tools/page.md", "Back to [the index](../here.md).\n")
        code, lines = run(root)
        if code != 0:
            print(f"the mended tree fails: exit {code}\n  " + "\n  ".join(lines))
            return 1
    print("check_paths_test: every planted problem found, the mended tree passes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
