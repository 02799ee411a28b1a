# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the option tables of docs/tools/*.md from the tools' parameter schema.

A table stands between the lines

    <!-- options: TOOL [SUBCOMMAND] --print-defaults=markdown -->
    <!-- end options -->

and is the output of that command (run from BIN): every key once, with its default, unit, allowed
values and meaning as the tool declares them. A tool that reads several config files prints one
table per file, each under a line **LABEL**; `<!-- options[LABEL]: ... -->` takes that one alone. `make docs-options` rewrites the tables; the test
OptionTables.DocsMatchTheSchema (tests/core/test_option_tables.cpp) fails while one is stale.

    python3 scripts/option_tables.py BIN [DOCS_DIR]
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from atomic_write import write_text  # noqa: E402

BEGIN = re.compile(r"^<!-- options(?:\[([^]]+)\])?: (.+) -->$")
END = "<!-- end options -->"


def section(rows, label, name):
    """The rows of the table under **label** (all rows without a label)."""
    if label is None:
        return rows
    head = "**" + label + "**"
    if head not in rows:
        sys.exit(f"option_tables: {name}: the command prints no table {head}")
    first = rows.index(head) + 2  # the heading and its blank line
    last = first
    while last < len(rows) and rows[last] != "":
        last += 1
    return rows[first:last]


def regenerate(text, bin_dir, name):
    out, lines, i = [], text.split("\n"), 0
    while i < len(lines):
        out.append(lines[i])
        m = BEGIN.match(lines[i])
        i += 1
        if not m:
            continue
        j = i
        while j < len(lines) and lines[j] != END:
            j += 1
        if j == len(lines):
            sys.exit(f"option_tables: {name}: '{lines[i - 1]}' has no '{END}' after it")
        args = m.group(2).split()
        table = subprocess.run([os.path.join(bin_dir, args[0])] + args[1:], check=True,
                               capture_output=True, text=True).stdout
        out.extend(section(table.rstrip("\n").split("\n"), m.group(1), name))
        i = j  # the END line is appended by the loop
    return "\n".join(out)


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    bin_dir = sys.argv[1]
    docs = sys.argv[2] if len(sys.argv) == 3 else os.path.join(os.path.dirname(__file__), "..", "docs", "tools")
    for f in sorted(os.listdir(docs)):
        if not f.endswith(".md"):
            continue
        path = os.path.join(docs, f)
        with open(path) as fh:
            old = fh.read()
        new = regenerate(old, bin_dir, path)
        if new != old:
            write_text(path, new)
            print(f"option_tables: rewrote {path}")


if __name__ == "__main__":
    main()
