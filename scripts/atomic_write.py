# SPDX-License-Identifier: GPL-3.0-or-later
"""Atomic text writes for the pipelines' Python steps, as libcommon's AtomicFile does for the
tools: a unique temporary `.<name>.tmp.XXXXXX` in the target's folder, written, fsynced and
renamed over the target, so a reader (or a second run on the same folder) never sees half a file
and two runs never share a temporary."""
import os
import tempfile


def write_text(path, text):
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix="." + os.path.basename(path) + ".tmp.")
    try:
        with os.fdopen(fd, "w", newline="") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        # mkstemp makes the file 0600; give it what open() would have (0666 minus the umask).
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
