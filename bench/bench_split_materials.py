#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmark of fe-solve's scalable solvers on two materials (Eq. 1's Newton systems on PETSc): a
# muscle block on a bone block, Krylov iterations per solve against activation, time per Newton
# iteration and fallbacks, for parallel.solver iterative and pressure_split against direct.
"""Krylov iterations per solve on a muscle block on a bone block (two materials).

The case (tests/mechanics/fe_mpi_cases.hpp, muscle_on_bone): the box 40 x 10 x 10 mm in hex8,
in series along the fibres: the cells with centroid x < 15 mm the cell set "bone" (the bone law
at its default E = 15 GPa, nu 0.3: about 1e5 times the muscle's shear modulus), the rest
"muscle" (the default law, fibres along x); the bone's end face at x = 0 clamped and the
muscle's at x = 40 mm clamped too (or, with --sliding, sliding on its plane); alpha ramped
0 -> 1 in 10 steps.

For every (size, solver, ranks) one fe-solve run with -v prints a row: the mean Krylov iterations
per solve in each step ('*': the fallback factorisation took a system, 'cN': N cut-backs), the
Newton iterations, the solve time per Newton iteration, the fallback systems and the reaction
on the muscle's end (x component) at the end.

Examples:
  python3 bench/bench_split_materials.py                      # 16x4x4 and 32x8x8 on 2 ranks
  python3 bench/bench_split_materials.py --sizes 32x8x8 --runs 3 --tight
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_parallel as bp  # noqa: E402  (the activity ramp, the process runner, the closing line)
import bench_solver_robustness as br  # noqa: E402  (the per-step Krylov counts of a -v log)

BONE = 0.015  # m: the cells with centroid x below this are bone


class Case:
    def __init__(self, a, work):
        self.a, self.work = a, work
        shim = argparse.Namespace(bin=a.bin, cell_type="hex8", alpha_max=1.0, threads=1, hex_patch="cell",
                                  split_keep=None, material={}, timeout=a.timeout)
        self.b = bp.Bench(shim, work)
        self.material = self.b.write("material.json", {"materials": [
            {"sets": ["muscle"], "law": "muscle"}, {"sets": ["bone"], "law": "bone"}]})
        end = ({"sliding": [{"set": "xmax", "plane": {"point": [bp.LENGTH, 0, 0], "normal": [1, 0, 0]}}]}
               if a.sliding else {})
        self.bc = self.b.write("bone-bc.json", dict(
            fixed=[{"set": "xmin"}] + ([] if a.sliding else [{"set": "xmax"}]),
            reactions=[{"set": "xmin"}, {"set": "xmax"}], **end))
        self.count = 0

    def mesh(self, cells):
        path = os.path.join(self.work, f"bone-{bp.name_of(cells)}.h5")
        if os.path.exists(path):
            return path
        box = self.b.write("box.json", {
            "cell_type": "hex8", "size": [bp.LENGTH, bp.WIDTH, bp.WIDTH], "cells": list(cells),
            "fibre_direction": [1, 0, 0],
            "regions": [{"name": "bone", "min": [-1, -1, -1], "max": [BONE, 1, 1]},
                        {"name": "muscle", "min": [BONE, -1, -1], "max": [1, 1, 1]}]})
        bp.run([self.b.tool("mesh"), "box", "-q", "-c", box, "-o", path], "mesh box")
        return path

    def solve(self, cells, solver, np_):
        self.count += 1
        tag = f"r{self.count}"
        cfg = {"time": {"grid": "uniform", "t_start": 0.1, "dt": 0.1, "t_end": 1.0},
               "output": {"vtk": False, "every": 1000000}, "threads": 1, "newton": {}}
        if np_ > 0:
            cfg["parallel"] = {"solver": solver}
        if self.a.tight:
            cfg["newton"].update({"residual_rtol": 1e-10, "krylov_forcing": 0})
            if np_ > 0:
                cfg["parallel"]["rtol"] = 1e-10
        cmd = [self.b.tool("fe-solve"), "-v", "--mesh", self.mesh(cells), "--activity", self.b.activity,
               "--bc", self.bc, "--material", self.material, "-c", self.b.write(tag + ".json", cfg),
               "-o", os.path.join(self.work, tag + ".h5")]
        if np_ > 0:
            cmd = ["mpirun", "-np", str(np_), "--bind-to", "none"] + cmd
        p = subprocess.run(cmd, capture_output=True, text=True, env=self.b.env, timeout=self.a.timeout)
        if self.a.logs:
            os.makedirs(self.a.logs, exist_ok=True)
            with open(os.path.join(self.a.logs, f"{bp.name_of(cells)}-{solver}-np{np_}-{tag}.log"), "w") as f:
                f.write(p.stderr)
        if p.returncode != 0:
            return {"failed": (p.stderr.strip().splitlines() or [f"exit {p.returncode}"])[-1],
                    "steps": br.steps_of(p.stderr)}
        m = bp.SUMMARY.search(p.stderr)
        with open(os.path.join(self.work, tag + ".forces.csv")) as f:
            header, *rows = [line.split(",") for line in f.read().split("\n") if line.strip()]
        column = header.index("xmax_fx_N")
        for name in os.listdir(self.work):
            if name.startswith(tag + "."):
                os.remove(os.path.join(self.work, name))
        newton = int(m.group(1))
        return {"failed": None, "steps": br.steps_of(p.stderr), "newton": newton,
                "ms_per_it": 1e3 * float(m.group(7)) / max(1, newton),
                "fallbacks": p.stderr.count("the iterative solver failed"),
                "force": float(rows[-1][column])}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sizes", nargs="+", type=bp.parse_cells, default=[(16, 4, 4), (32, 8, 8)], metavar="NXxNYxNZ",
                   help="cells per axis (default 16x4x4 32x8x8); the bone is the cells with centroid x < 15 mm")
    p.add_argument("--solvers", nargs="+", choices=["direct", "iterative", "pressure_split"],
                   default=["direct", "iterative", "pressure_split"], help="parallel.solver values")
    p.add_argument("--np", nargs="+", type=int, default=[2], help="rank counts (default 2; 0: the serial tool)")
    p.add_argument("--runs", type=int, default=1, help="runs of each; the time per Newton iteration is their median")
    p.add_argument("--sliding", action="store_true", help="the muscle's end face slides on its plane")
    p.add_argument("--tight", action="store_true",
                   help="Newton to 1e-10 of the force scale and every linear solve to 1e-10 (krylov_forcing 0)")
    p.add_argument("--logs", metavar="DIR", help="write the -v log of every run to DIR")
    p.add_argument("--bin", default=os.environ.get("MUMODEL_BIN", "build/bin"), help="folder of the tools")
    p.add_argument("--timeout", type=float, default=3600, help="seconds after which a run counts as failed")
    a = p.parse_args()
    work = tempfile.mkdtemp(prefix="bench-bone-")
    try:
        c = Case(a, work)
        print(f"muscle on bone ({'sliding' if a.sliding else 'clamped'} muscle end): Krylov iterations per "
              f"solve at alpha = 0.1 ... 1 ('*': fallback factorisation, 'cN': N cut-backs), load {bp.load():.2f}")
        print(br.step_header(30, 14))
        for cells in a.sizes:
            for solver in a.solvers:
                for np_ in a.np:
                    if np_ == 0 and solver != "direct":
                        continue
                    fs = [c.solve(cells, solver, np_) for _ in range(a.runs)]
                    f = dict(fs[0])
                    what = f"{bp.name_of(cells)} " + (f"np {np_} {solver}" if np_ else "serial")
                    f["failed"] = next((g["failed"] for g in fs if g["failed"]), None)
                    if not f["failed"]:
                        f["ms_per_it"] = statistics.median(g["ms_per_it"] for g in fs)
                    print(br.step_row(what, f, 30, ">14.9f"))
                    sys.stdout.flush()
    except bp.Failure as e:
        print(f"bench_split_materials: error: {e}", file=sys.stderr)
        return 1
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
