#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every repository path a document or a source comment names exists, and nothing points outside.

Scans README.md, docs/**/*.md, bench/results/*.md, pipelines/**/README.md (their whole text) and
the comments of the C++, Python, shell, CMake and Make sources for repository-relative paths
(docs/..., libcommon/..., tools/..., pipelines/..., tests/..., bench/..., testdata/..., scripts/...,
python/..., fuzz/...) and for relative Markdown links, and fails listing every one that names no
file or folder. It also fails on any tracked text file that sends the reader where they cannot
follow: the design or reference notes kept outside the repository, the folder they live in, or an
issue number (say the reason instead).

    check_paths.py --source REPO        exit 0 when all is well, 1 listing file:line: problem
"""
import argparse
import os
import re
import subprocess
import sys

ROOTS = ("docs", "libcommon", "tools", "pipelines", "tests", "bench", "testdata", "scripts", "python",
         "fuzz")
# A path starts at a top-level folder not preceded by a path or word character (so /usr/share/doc,
# a URL's .../tools/... or python3-h5py do not count) and runs over path characters.
PATH_RE = re.compile(r"(?<![\w./\-~$])((?:%s)/[\w.+\-/]*)" % "|".join(ROOTS))
# [text](target) in Markdown; the target up to a space or the closing parenthesis.
LINK_RE = re.compile(r"\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
# Built from pieces so that this file does not match itself.
FORBIDDEN = [
    (re.compile(r"\b" + "DESIGN" + r"\.md\b"), "cites a design note outside the repository (docs/design.md is the design)"),
    (re.compile(r"\b" + "REFERENCE" + r"\.md\b"), "cites a reference note outside the repository (docs/parameters.md holds the values)"),
    (re.compile("/work" + "/shared"), "points outside the repository"),
    (re.compile(r"\.\./" + "shared" + r"\b"), "points outside the repository"),
    (re.compile(r"\bissues?\s*#?\s*\d+", re.IGNORECASE), "names an issue number nobody can look up: say the reason"),
    (re.compile(r"\b" + "REFERENCE" + r"\s+reading"), "cites a reading by the outside note's name (say docs/parameters.md, reading N)"),
    (re.compile(r"\b" + "DESIGN" + r"\s+(?:section|note)"), "cites the outside design note (docs/design.md is the design)"),
]
SOURCE_EXT = {".cpp", ".hpp", ".h", ".cc", ".c", ".py", ".sh", ".cmake", ".gp", ".geo"}
SOURCE_NAMES = {"CMakeLists.txt", "Makefile"}
# Generated, third-party or byte-exact files: not read.
SKIP_PREFIXES = ("testdata/fuzz/", "build")


def tracked_files(src):
    try:
        out = subprocess.run(["git", "-C", src, "ls-files", "-z"], check=True, capture_output=True).stdout
        names = [n for n in out.decode().split("\0") if n]
        if names:
            return names
    except (OSError, subprocess.CalledProcessError):
        pass
    names = []  # a release tarball: walk the tree
    for d, dirs, files in os.walk(src):
        dirs[:] = [x for x in dirs if not x.startswith((".git", "build", "out"))]
        names += [os.path.relpath(os.path.join(d, f), src) for f in files]
    return names


def is_doc(name):
    return (name == "README.md" or (name.startswith(("docs/", "bench/results/")) and name.endswith(".md"))
            or (name.startswith("pipelines/") and os.path.basename(name) == "README.md"))


def is_source(name):
    base = os.path.basename(name)
    return not name.startswith("testdata/") and (os.path.splitext(base)[1] in SOURCE_EXT or base in SOURCE_NAMES
                                                 or name.startswith(".ci/"))


def comments(name, lines):
    """(line number, comment text) of a source file's comments."""
    cxx = os.path.splitext(name)[1] in {".cpp", ".hpp", ".h", ".cc", ".c", ".geo"}
    in_block = False
    for i, line in enumerate(lines, 1):
        if cxx:
            text = ""
            rest = line
            while rest:
                if in_block:
                    end = rest.find("*/")
                    text += rest if end < 0 else rest[:end]
                    if end < 0:
                        break
                    in_block, rest = False, rest[end + 2:]
                    continue
                m = re.search(r'//|/\*|"(?:[^"\\]|\\.)*"', rest)
                if not m:
                    break
                if m.group(0) == "//":
                    text += rest[m.end():]
                    break
                if m.group(0) == "/*":
                    in_block, rest = True, rest[m.end():]
                    continue
                rest = rest[m.end():]  # a string literal: code, not a comment
            if text:
                yield i, text
        else:
            m = re.search(r"(?:^|\s)#(?!!)(.*)", line)
            if m:
                yield i, m.group(1)


def is_pattern(text, m):
    """A path with a placeholder (bench/bench_<area>.cpp, testdata/fuzz/fuzz_*, testdata/PATH)."""
    after = text[m.end():m.end() + 3]
    if after[:1] in ("<", "{", "*", "[") or after == "...":
        return True
    return any(re.fullmatch(r"[A-Z][A-Z_]*", part) for part in m.group(1).split("/"))


class Tree:
    def __init__(self, src):
        self.src = src
        self.ignored = {}

    def generated(self, path):
        """git ignores it: an output the tools or studies write (pipelines/*/out/, ...)."""
        if path not in self.ignored:
            try:
                r = subprocess.run(["git", "-C", self.src, "check-ignore", "-q", "--no-index", path],
                                   capture_output=True)
                self.ignored[path] = r.returncode == 0
            except OSError:
                self.ignored[path] = False
        return self.ignored[path]

    def exists(self, path, where):
        """path exists from the top folder, or from the naming file's folder or one above it."""
        path = path.rstrip(".,;:")
        if not path:
            return True
        d = os.path.dirname(where)
        while True:
            if os.path.exists(os.path.join(self.src, d, path)):
                return True
            if not d:
                return self.generated(path)
            d = os.path.dirname(d)


def check(src):
    problems = []
    tree = Tree(src)
    for name in sorted(tracked_files(src)):
        if name.startswith(SKIP_PREFIXES) or name.startswith("tests/docs/check_paths"):
            continue
        full = os.path.join(src, name)
        try:
            with open(full, encoding="utf-8") as f:
                lines = f.read().splitlines()
        except (UnicodeDecodeError, OSError):
            continue  # binary
        for i, line in enumerate(lines, 1):
            for pattern, why in FORBIDDEN:
                if pattern.search(line):
                    problems.append(f"{name}:{i}: {why}: {pattern.search(line).group(0)}")
        if is_doc(name):
            texts = list(enumerate(lines, 1))
        elif is_source(name):
            texts = list(comments(name, lines))
        else:
            continue
        for i, text in texts:
            bare = re.sub(r"\]\([^)\s]+", "](", text) if is_doc(name) else text  # links: below
            for m in PATH_RE.finditer(bare):
                p = m.group(1)
                if not is_pattern(bare, m) and not tree.exists(p, name):
                    problems.append(f"{name}:{i}: no such path: {p.rstrip('.,;:')}")
            if is_doc(name):
                for m in LINK_RE.finditer(text):
                    target = m.group(1).split("#", 1)[0]
                    if not target or re.match(r"^[a-z][a-z0-9+.\-]*:", target):
                        continue  # an anchor in the page, or a URL
                    if not os.path.exists(os.path.normpath(os.path.join(src, os.path.dirname(name), target))):
                        problems.append(f"{name}:{i}: broken link: {m.group(1)}")
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source", required=True, help="the repository's top folder")
    args = ap.parse_args()
    problems = check(os.path.abspath(args.source))
    for p in problems:
        print(p)
    if problems:
        print(f"check_paths: {len(problems)} problem(s)", file=sys.stderr)
        return 1
    print("check_paths: every named path exists, nothing points outside the repository")
    return 0


if __name__ == "__main__":
    sys.exit(main())
