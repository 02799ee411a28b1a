#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmark of the robustness of fe-solve's linear solvers under mpirun (Eq. 1's Newton systems
# on PETSc): Krylov iterations per solve against activation and stiffness contrast, at two mesh
# sizes, and the time per Newton iteration on 1 and 2 ranks.
"""Krylov iterations per linear solve against activation and stiffness contrast.

The case is bench_parallel.py's isometric musculotendon cuboid (40 x 10 x 10 mm hex8, fibres
along x, both x ends fixed, alpha ramped 0 -> 1 in 10 steps, default material otherwise) with
four stiffness contrasts:

  muscle   no end regions: muscle throughout;
  x1000    the default tendon (gamma 0) at both ends, about 1000 times the muscle's shear modulus;
  x1e5     the end regions' tendon constants c1, c2, c3 scaled 100 times: 1e5 times the muscle
           (a bone-like block at each end, still the muscle's law and material);
  bone     x1000 on a bone slab, its own material: the cells of the lowest third of the height
           (z < 10/3 mm) are cell set "bone" (law "bone", E --bone-e, default 15 GPa, nu 0.3: shear
           modulus 1.5e5 times the muscle's 2 (c1 + c2), 150 times the tendon's), the rest
           "musculotendon" (the default muscle material, tendon at both ends), made with `mesh box`
           and `mesh sets` (cell sets by box); both x ends of both fixed. (Muscle alone on the
           slab would not deform: a uniformly active block with both ends fixed is in equilibrium
           at u = 0.)

For every (size, contrast, solver, ranks) it runs fe-solve once with -v and prints one row: the
mean Krylov iterations per linear solve in each step (failed attempts' iterations included;
'*' marks a step where the iterative solver handed over to the fallback factorisation,
'cN' a step with N cut-backs, 'fail' the step where the run stopped), the Newton iterations,
the solve time per Newton iteration, the fallback systems and the xmax reaction at the end.

Examples:
  python3 bench/bench_solver_robustness.py                        # 24x6x6 and 48x12x12, np 1 and 2
  python3 bench/bench_solver_robustness.py --sizes 16x4x4 --np 2 --solvers pressure_split
  python3 bench/bench_solver_robustness.py --fallback none        # the solvers alone (today's main)
  python3 bench/bench_solver_robustness.py --contrasts bone --solvers iterative --np 2 \
      --near-nulls rigid rigid_per_material                          # GAMG's near-null space per body
"""
import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_parallel as bp  # noqa: E402  (the cuboid, the activity and the process runner)

TENDON = {"c1": 3.56e7, "c2": 3.86e6, "c3": 2.0e7}  # the default tendon's constants [Pa]
CONTRASTS = {"muscle": None, "x1000": 1.0, "x1e5": 100.0, "bone": None}  # tendon constants' factor; None: no tendon
BONE_TOP = bp.WIDTH / 3.0  # m: a node plane at 6 and 12 cells across (2 and 4 cells of bone)
STEP = re.compile(r"fe-solve: step (\d+)/(\d+) t=([0-9.eE+-]+) s, (\d+) iterations.*?(?:, (\d+) cut-backs)?, "
                  r"predictor")
SOLVE = re.compile(r"linear solve: (?:Krylov (\d+) iterations failed, )?(?:factorised \(([^)]*)\)(?:, )?)?"
                   r"(?:Krylov (\d+) iterations)?")
FAILED_AT = re.compile(r"step (\d+) \(t = ([0-9.]+) s\) did not converge")


def steps_of(err):
    """Per step: (mean Krylov iterations per solve, fallback used, cut-backs); and the fallback count."""
    rows, its, fallback = [], [], False
    for line in err.splitlines():
        if "the iterative solver failed" in line:
            fallback = True
        m = SOLVE.search(line)
        if m and "linear solve:" in line:
            its.append(int(m.group(1) or 0) + int(m.group(3) or 0))
            continue
        m = STEP.search(line)
        if m:
            rows.append((sum(its) / max(1, len(its)), fallback, int(m.group(5) or 0)))
            its, fallback = [], False
    return rows


def step_header(width, force_width):
    """The header of step_row's table."""
    return (f"{'case':<{width}} " + " ".join(f"{k / 10:>6.1f}" for k in range(1, 11)) +
            f"  {'newton':>6} {'ms/it':>7} {'fallbk':>6} {'force_N':>{force_width}}")


def step_row(what, f, width, force_format):
    """One table row: the mean Krylov iterations per solve of every step ('*' fallback, 'cN' N
    cut-backs), then 'fail' and why, or the Newton iterations, ms per Newton iteration, fallback
    systems and the reaction."""
    cols = [f"{mean:.0f}{'*' if fb else ''}{f'c{cut}' if cut else ''}" for mean, fb, cut in f["steps"]]
    if f["failed"]:
        return f"{what:<{width}} " + " ".join(f"{c:>6}" for c in cols + ["fail"]) + f"  {f['failed']}"
    return (f"{what:<{width}} " + " ".join(f"{c:>6}" for c in cols) +
            f"  {f['newton']:>6} {f['ms_per_it']:>7.0f} {f['fallbacks']:>6} {f['force']:{force_format}}")


class Robustness:
    def __init__(self, a, work):
        self.a, self.work = a, work
        shim = argparse.Namespace(bin=a.bin, cell_type="hex8", alpha_max=1.0, threads=1, hex_patch="cell",
                                  split_keep=None, material={}, timeout=a.timeout)
        self.b = bp.Bench(shim, work)
        self.count = 0

    def mesh(self, cells, contrast):
        if contrast == "bone":
            return self.bone_mesh(cells)
        if contrast != "muscle":
            return self.b.mesh(cells)
        path = os.path.join(self.work, f"muscle-{bp.name_of(cells)}.h5")
        if not os.path.exists(path):
            cfg = self.b.write(f"muscle-{bp.name_of(cells)}.json", {
                "cell_type": "hex8", "size": [bp.LENGTH, bp.WIDTH, bp.WIDTH], "cells": list(cells),
                "fibre_direction": [1, 0, 0]})
            bp.run([self.b.tool("mesh"), "box", "-q", "-c", cfg, "-o", path], "mesh box")
        return path

    def bone_mesh(self, cells):
        """The musculotendon cuboid with its lowest third a cell set 'bone', the rest 'musculotendon'."""
        path = os.path.join(self.work, f"bone-{bp.name_of(cells)}.h5")
        if not os.path.exists(path):
            big = 1.0  # m: beyond the mesh
            cfg = self.b.write(f"bone-{bp.name_of(cells)}.json", {"cell_sets": [
                {"name": "bone", "min": [-big, -big, -big], "max": [big, big, BONE_TOP]},
                {"name": "musculotendon", "min": [-big, -big, -big], "max": [big, big, big], "exclude": ["bone"]}]})
            bp.run([self.b.tool("mesh"), "sets", self.b.mesh(cells), "-q", "-c", cfg, "-o", path], "mesh sets")
        return path

    def solve(self, cells, contrast, solver, np_, variant=("", ""), near_null=None):
        self.count += 1
        tag = f"r{self.count}"
        cfg = {"time": {"grid": "uniform", "t_start": 0.1, "dt": 0.1, "t_end": 1.0},
               "output": {"vtk": False, "every": 1000000}, "threads": 1}
        if np_ > 0:
            cfg["parallel"] = {"solver": solver}
            if self.a.fallback:
                cfg["parallel"]["fallback"] = self.a.fallback
            options = " ".join(o for o in (self.a.petsc_options, variant[1]) if o)
            if options:
                cfg["parallel"]["petsc_options"] = options
            if self.a.give_up_from is not None:
                cfg["parallel"]["give_up_from"] = self.a.give_up_from
            if self.a.give_up_recent is not None:
                cfg["parallel"]["give_up_recent"] = self.a.give_up_recent
            if self.a.max_iterations:
                cfg["parallel"]["max_iterations"] = self.a.max_iterations
            if near_null:
                cfg["parallel"]["near_null"] = near_null
        cfg["newton"] = {}
        if self.a.max_cutbacks is not None:
            cfg["newton"]["max_cutbacks"] = self.a.max_cutbacks
        if self.a.tight:  # every run to the same equilibrium, so that reactions compare to 1e-8
            cfg["newton"].update({"residual_rtol": 1e-10, "krylov_forcing": 0})
            if np_ > 0:
                cfg["parallel"]["rtol"] = 1e-10
        material = {}
        if CONTRASTS[contrast] is not None and CONTRASTS[contrast] != 1.0:
            material["tendon"] = {k: v * CONTRASTS[contrast] for k, v in TENDON.items()}
        if contrast == "bone":
            material["materials"] = [{"sets": ["musculotendon"], "law": "muscle"},
                                     {"sets": ["bone"], "law": "bone", "E": self.a.bone_e, "nu": 0.3}]
        cmd = [self.b.tool("fe-solve"), "-v", "--mesh", self.mesh(cells, contrast), "--activity", self.b.activity,
               "--bc", self.b.bc, "-c", self.b.write(tag + ".json", cfg), "-o", os.path.join(self.work, tag + ".h5")]
        if material:
            cmd += ["--material", self.b.write(tag + "-material.json", material)]
        if np_ > 0:
            cmd = ["mpirun", "-np", str(np_), "--bind-to", "none"] + cmd
        what = f"{bp.name_of(cells)} {contrast} " + (f"np {np_} {solver}" if np_ else "serial") + \
            (f" {variant[0]}" if variant[0] else "") + (f" {near_null}" if near_null else "")
        # Its own process group, so that a timeout also ends the ranks mpirun started.
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=self.b.env,
                             start_new_session=True)
        try:
            out, err = p.communicate(timeout=self.a.timeout)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.communicate()
            return {"what": what, "failed": f"no result after {self.a.timeout} s", "steps": []}
        for folder in [self.a.logs] + ([self.a.failed_logs] if p.returncode != 0 else []):
            if folder:  # the run's -v log, to see why it went as it did
                os.makedirs(folder, exist_ok=True)
                with open(os.path.join(folder, what.replace(" ", "_") + ".log"), "w") as f:
                    f.write(err + (out or ""))
        if p.returncode != 0:  # a run that stops is what the table measures
            m = FAILED_AT.search(err)
            return {"what": what, "steps": steps_of(err),
                    "failed": f"exit {p.returncode}, stops at t = {float(m.group(2)):.1f} s" if m else
                    (err.strip().splitlines() or ["exit " + str(p.returncode)])[-1]}
        m = bp.SUMMARY.search(err)
        with open(os.path.join(self.work, tag + ".forces.csv")) as f:
            last = [line.split(",") for line in f.read().split("\n")[1:] if line.strip()][-1]
        for p in os.listdir(self.work):
            if p.startswith(tag + ".") or p.startswith(tag + "-"):
                os.remove(os.path.join(self.work, p))
        newton = int(m.group(1))
        wall = None
        fb = re.findall(r"the iterative solver failed", err)
        return {"what": what, "failed": None, "steps": steps_of(err), "newton": newton,
                "ms_per_it": 1e3 * float(m.group(7)) / max(1, newton), "wall": wall,
                "fallbacks": len(fb), "force": float(last[1])}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sizes", nargs="+", type=bp.parse_cells, default=[(24, 6, 6), (48, 12, 12)], metavar="NXxNYxNZ",
                   help="cuboid cells per axis (default 24x6x6 48x12x12)")
    p.add_argument("--contrasts", nargs="+", choices=list(CONTRASTS), default=list(CONTRASTS),
                   help="stiffness contrasts (default all)")
    p.add_argument("--solvers", nargs="+", choices=["direct", "iterative", "pressure_split"],
                   default=["direct", "pressure_split", "iterative"], help="parallel.solver values")
    p.add_argument("--np", nargs="+", type=int, default=[1, 2], help="rank counts (default 1 2; 0: the serial tool)")
    p.add_argument("--fallback", choices=["mumps", "superlu_dist", "none"],
                   help="parallel.fallback (default: not set, the tool's default; none: the iterative solvers alone)")
    p.add_argument("--max-iterations", type=int, help="parallel.max_iterations (default: the tool's, 1000)")
    p.add_argument("--petsc-options", default="", help="parallel.petsc_options, e.g. '-fieldsplit_u_pc_type lu'")
    p.add_argument("--variants", nargs="+", default=[], metavar="NAME=OPTIONS",
                   help="PETSc option sets run in turn for the iterative solvers, each a row NAME "
                        "(e.g. 'sor=-fieldsplit_u_mg_levels_pc_type sor'; 'default=' the defaults)")
    p.add_argument("--near-nulls", nargs="+", choices=["rigid", "rigid_per_material"], default=[],
                   help="parallel.near_null values run in turn for the iterative solvers (default: not set, the tool's)")
    p.add_argument("--bone-e", type=float, default=1.5e10, help="the bone contrast's Young's modulus [Pa] (default 1.5e10)")
    p.add_argument("--give-up-from", type=int, help="parallel.give_up_from (default: the tool's; 0: never)")
    p.add_argument("--give-up-recent", type=float,
                   help="parallel.give_up_recent (default: the tool's; 1: the mean rate since the start of a solve)")
    p.add_argument("--tight", action="store_true",
                   help="Newton to 1e-10 of the force scale and every linear solve to 1e-10 (krylov_forcing 0), "
                        "so that the runs' reactions agree to 1e-8; the force is printed to 1e-9 N")
    p.add_argument("--failed-logs", metavar="DIR", help="write the -v log of every run that stops to DIR")
    p.add_argument("--logs", metavar="DIR", help="write the -v log of every run to DIR (stderr, then stdout: PETSc's monitors)")
    p.add_argument("--max-cutbacks", type=int, help="newton.max_cutbacks (default: the tool's, 8)")
    p.add_argument("--bin", default=os.environ.get("MUMODEL_BIN", "build/bin"), help="folder of the tools")
    p.add_argument("--timeout", type=float, default=3600, help="seconds after which a run counts as failed")
    a = p.parse_args()
    work = tempfile.mkdtemp(prefix="bench-robust-")
    try:
        r = Robustness(a, work)
        print(f"Krylov iterations per linear solve in the steps alpha = 0.1 ... 1 ('*': fallback factorisation, "
              f"'cN': N cut-backs), parallel.fallback {a.fallback or 'default'}, load {bp.load():.2f}")
        print(step_header(48, 10))
        for cells in a.sizes:
            for contrast in a.contrasts:
                for solver in a.solvers:
                    variants = [v.split("=", 1) for v in a.variants] if solver != "direct" else []
                    nulls = a.near_nulls if solver != "direct" else []
                    for np_, variant, nn in [(n, v, x) for n in a.np for v in (variants or [("", "")])
                                             for x in (nulls or [None])]:
                        if np_ == 0 and solver != "direct":
                            continue
                        f = r.solve(cells, contrast, solver, np_, variant, nn)
                        print(step_row(f["what"], f, 48, ">14.9f" if a.tight else ">10.5f"))
                        sys.stdout.flush()
    except bp.Failure as e:
        print(f"bench_solver_robustness: error: {e}", file=sys.stderr)
        return 1
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
