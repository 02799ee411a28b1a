# SPDX-License-Identifier: GPL-3.0-or-later
# The self-tests of the repository checks (tests/docs/check_paths_test.py,
# tests/layering/check_layers_test.py) plant files in a made-up tree and run the check on it.
import os
import subprocess
import sys


def write(root, name, text):
    path = os.path.join(root, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def checker(check):
    """A function of a tree's root giving the exit code and sorted output lines of `check --source root`."""
    def run(root):
        r = subprocess.run([sys.executable, check, "--source", root], capture_output=True, text=True)
        return r.returncode, sorted(r.stdout.splitlines())
    return run
