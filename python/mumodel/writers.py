# SPDX-License-Identifier: GPL-3.0-or-later
"""Writing the artefacts a user brings (an activity, an innervation, a fibre field) so that the
tools read them and `inspect --verify` passes: the layouts of docs/artefacts.md, the checks of
the tools' readers made here first, provenance with the SHA-256 of every input, and an atomic
write (a temporary beside the output, renamed when complete)."""
import hashlib
import json
import os
import shlex
import subprocess
import sys
import tempfile

import h5py
import numpy as np

from .artefact import FORMATS, read

PRODUCER = "mumodel-python 0.1.0"


def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 16), b""):
            h.update(chunk)
    return h.hexdigest()


class _Writer:
    """An artefact written to a unique temporary in the output's folder and renamed over the
    output on success (on failure the temporary goes and an earlier output stays)."""

    def __init__(self, path, fmt, parameters, inputs):
        self.path = os.fspath(path)
        folder = os.path.dirname(os.path.abspath(self.path))
        if not os.path.isdir(folder):
            raise ValueError("%s: output folder '%s' does not exist" % (self.path, folder))
        self.fmt, self.parameters = fmt, parameters or {}
        self.inputs = [{"path": os.fspath(p), "sha256": sha256_file(p)} for p in inputs]
        fd, self.tmp = tempfile.mkstemp(prefix="." + os.path.basename(self.path) + ".tmp.", dir=folder)
        os.close(fd)

    def __enter__(self):
        self.f = h5py.File(self.tmp, "w", track_order=False)
        a = self.f.attrs
        a["format"] = self.fmt
        a.create("format_version", FORMATS[self.fmt], dtype="<i8")
        a["producer"] = PRODUCER
        a["command"] = " ".join(shlex.quote(w) for w in sys.argv) if sys.argv and sys.argv[0] else "python"
        a["parameters"] = json.dumps(self.parameters, sort_keys=True)
        a["inputs"] = json.dumps(self.inputs)
        return self

    def data(self, name, values, unit, dtype):
        d = self.f.create_dataset(name, data=np.ascontiguousarray(values, dtype=dtype))
        d.attrs["unit"] = unit
        return d

    def __exit__(self, kind, err, tb):
        self.f.close()
        if kind is None:
            with open(self.tmp, "rb+") as f:
                os.fsync(f.fileno())
            os.replace(self.tmp, self.path)
        else:
            os.unlink(self.tmp)
        return False


def write_activity(path, time, alpha, discharges=None, kind="motor-units", parameters=None, inputs=()):
    """alpha_i(t) as mumodel.activity: `time` (n_t, s, strictly increasing), `alpha` (n_t x
    n_units, in [0, 1], Eq. 15's normalised activation); `discharges`: optional list of the
    discharge times of each unit (s), which metrics force needs to start its clock."""
    time = np.asarray(time, dtype=float)
    alpha = np.asarray(alpha, dtype=float)
    if alpha.ndim == 1:
        alpha = alpha[:, None]
    if kind not in ("motor-units", "constant"):
        raise ValueError("%s: kind is '%s', expected 'motor-units' or 'constant'" % (path, kind))
    if time.ndim != 1 or len(time) == 0 or not np.all(np.isfinite(time)) or np.any(np.diff(time) <= 0):
        raise ValueError("%s: time must be a non-empty strictly increasing list of finite seconds" % path)
    if alpha.shape[0] != len(time) or alpha.shape[1] == 0:
        raise ValueError("%s: alpha has shape %s, expected (%d, n_units)" % (path, alpha.shape, len(time)))
    if not np.all((alpha >= 0) & (alpha <= 1)):
        raise ValueError("%s: alpha must lie in [0, 1]" % path)
    with _Writer(path, "mumodel.activity", parameters, inputs) as w:
        w.f.attrs["kind"] = kind
        w.data("time", time, "s", "<f8")
        w.data("alpha", alpha, "1", "<f8")
        if discharges is not None:
            if len(discharges) != alpha.shape[1]:
                raise ValueError("%s: %d discharge lists for %d units" % (path, len(discharges), alpha.shape[1]))
            spikes = [np.sort(np.asarray(d, dtype=float)) for d in discharges]
            offsets = np.concatenate([[0], np.cumsum([len(s) for s in spikes])])
            w.data("spike_offsets", offsets, "1", "<i8")
            w.data("spike_times", np.concatenate(spikes) if offsets[-1] else np.zeros(0), "s", "<f8")


def activity_from_discharges(path, discharges, duration, innervation, config=None, mu_activity="mu-activity",
                             time_step=None, seed=1):
    """An activity from measured discharge times (e.g. a decomposed HD-EMG recording): one list
    of times (s) per motor unit, unit 1 the smallest. mu-activity's `discharges` protocol turns
    them into alpha_i(t) with its motor-neuron and cross-bridge model (docs/activity.md);
    `innervation` gives the unit count and sizes. `config`: further mu-activity settings (a dict,
    merged); the config used is written beside the output as <output>.json and recorded."""
    units = read(innervation, expect="mumodel.innervation").n_units
    if len(discharges) != units:
        raise ValueError("%s: %d discharge lists for the %d units of %s" % (path, len(discharges), units, innervation))
    cfg = dict(config or {})
    cfg["protocol"] = dict(cfg.get("protocol", {}), kind="discharges", duration=float(duration),
                           discharges=[sorted(float(t) for t in d) for d in discharges])
    if time_step is not None:
        cfg["output"] = dict(cfg.get("output", {}), time_step=float(time_step))
    cfg_path = os.fspath(path) + ".json"
    with open(cfg_path, "w") as f:
        json.dump(cfg, f, indent=1)
    cmd = [mu_activity, "--config", cfg_path, "--innervation", os.fspath(innervation), "--seed", str(seed),
           "--quiet", "-o", os.fspath(path)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError("%s failed (exit %d): %s" % (" ".join(cmd), r.returncode, r.stderr.strip()))
    return read(path)


def write_innervation(path, unit, scaffolds, n_units=None, anchor=None, parameters=None):
    """The owning unit (0-based, -1: none) of every scaffold of `scaffolds` (a mumodel.scaffolds
    file) as mumodel.innervation. Ratios are counted from `unit`; each unit's reference seed is
    its first scaffold; R and D (Eqs. 10-11) are recorded as 0, as no growth made them; the
    anchor defaults to the mean seed and W to the identity."""
    sc = read(scaffolds, expect="mumodel.scaffolds")
    unit = np.asarray(unit, dtype=np.int64)
    n_sc = len(sc["seeds"])
    if unit.shape != (n_sc,):
        raise ValueError("%s: %d units given for the %d scaffolds of %s" % (path, unit.size, n_sc, scaffolds))
    n_units = int(n_units if n_units is not None else unit.max() + 1)
    if n_units <= 0 or np.any(unit < -1) or np.any(unit >= n_units):
        raise ValueError("%s: unit indices must be -1 or 0 .. n_units - 1" % path)
    ratio = np.bincount(unit[unit >= 0], minlength=n_units).astype(np.int64)
    ref = np.array([np.flatnonzero(unit == i)[0] if ratio[i] else -1 for i in range(n_units)], dtype=np.int64)
    anchor = np.asarray(anchor if anchor is not None else sc["seeds"].mean(axis=0), dtype=float)
    with _Writer(path, "mumodel.innervation", parameters, [scaffolds]) as w:
        w.f.attrs.create("n_units", n_units, dtype="<i8")
        w.data("unit", unit, "1", "<i4")
        w.data("ratio", ratio, "1", "<i8")
        w.data("ratio_target", ratio, "1", "<i8")
        w.data("reference_seed", ref, "1", "<i8")
        w.data("final_R", np.zeros(n_units), "m", "<f8")
        w.data("final_D", np.zeros(n_units), "m", "<f8")
        w.data("anchor", anchor, "m", "<f8")
        w.data("W", np.eye(3), "1", "<f8")


def write_fibre_field(path, mesh, directions, location="cell", parameters=None):
    """A copy of the mesh artefact `mesh` with its fibre field a0 replaced: `directions` (one
    vector per cell or per node, normalised here; a zero vector is refused)."""
    m = read(mesh, expect="mumodel.mesh")
    d = np.asarray(directions, dtype=float)
    n = len(m["cells"]) if location == "cell" else len(m["nodes"])
    if location not in ("cell", "node") or d.shape != (n, 3):
        raise ValueError("%s: fibre directions of shape %s, expected (%d, 3) at %ss" % (path, d.shape, n, location))
    norm = np.linalg.norm(d, axis=1)
    if not np.all(np.isfinite(norm)) or np.any(norm == 0):
        raise ValueError("%s: every fibre direction must be a finite non-zero vector" % path)
    with _Writer(path, "mumodel.mesh", dict(m.parameters, fibre_field=location), [mesh]) as w:
        for name, v in m.datasets.items():
            if name == "fields/fibre_direction":
                v = d / norm[:, None]
            w.data(name, v, m.units.get(name, "1"), v.dtype)
        for group in ("node_sets", "side_sets", "cell_sets"):
            w.f.require_group(group)
        for obj, attrs in m.attrs.items():
            if obj == "/":
                continue
            for k, v in attrs.items():
                w.f[obj].attrs[k] = v
        w.f["fields/fibre_direction"].attrs["location"] = location
        w.f["cells"].attrs["cell_type"] = m.attrs["cells"]["cell_type"]
