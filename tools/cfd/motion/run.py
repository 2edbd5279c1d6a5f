"""Builds, meshes, solves and reduces one case of tools/cfd/motion/cases.tsv
(the lean and the fluctuation, docs/cfd.md).

    python3 tools/cfd/motion/run.py RUNDIR NAME KIND DRILL PRESSURE GAP RHO_OVER_RC REFINE ITERATIONS LEAN_X LEAN_Y DOMAIN DURATION

KIND is lean (steady, simpleFoam) or urans (simpleFoam, then pimpleFoam
for DURATION seconds); DOMAIN is half or full.  Prints `key<TAB>value`
lines on stdout as tools/cfd/case/run.py does."""
import math
import os
import re
import shutil
import sys
import time

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.join(os.path.dirname(HERE), "case")
if not os.path.isdir(CASE):
    CASE = os.path.join(HERE, "case")
sys.path.insert(0, HERE)
sys.path.insert(0, CASE)

import lean  # noqa: E402
import run as base  # noqa: E402
import urans  # noqa: E402
from foam import DRILLS, flux_function, forces_function  # noqa: E402


def set_boundary_types(case, full):
    if not full:
        base.set_boundary_types(case)
        return
    path = os.path.join(case, "constant", "polyMesh", "boundary")
    txt = open(path).read()
    for name in ("cone", "sheet"):
        txt, n = re.subn(r"(\n\s*%s\s*\n\s*\{\s*\n\s*type\s+)patch;" % name, r"\1wall;", txt)
        if n != 1:
            sys.exit(f"plenum: the mesh of {case} has no patch {name}")
    txt = re.sub(r"\n\s*physicalType\s+\w+;", "", txt)
    open(path, "w").write(txt)


def main(argv):
    rundir, name, kind, drill, dp, gap, rho_rc, refine, iters, lx, ly, domain, duration = argv
    drill, dp, gap, rho_rc, refine = int(drill), float(dp), float(gap), float(rho_rc), float(refine)
    iters, lx, ly = int(iters), float(lx), float(ly)
    duration = 0.0 if duration == "-" else float(duration)
    full = domain == "full"
    case = os.path.join(rundir, name)
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(case)
    env = base.foam_env()
    t0 = time.time()
    rho = rho_rc * lean.cone.RIM
    info = lean.write_case(case, drill, dp, gap, rho, refine=refine, iters=iters,
                           lean_x=lx, lean_y=ly, full=full)
    base.sh(case, env, "gmsh", "gmsh", "-3", "cone.geo", "-o", "mesh.msh")
    base.sh(case, env, "gmshToFoam", "gmshToFoam", "mesh.msh")
    os.remove(os.path.join(case, "mesh.msh"))
    set_boundary_types(case, full)
    base.sh(case, env, "transformPoints", "transformPoints", "-scale", "(0.001 0.001 0.001)")
    base.sh(case, env, "checkMesh", "checkMesh")
    base.sh(case, env, "simpleFoam", "simpleFoam")
    res = base.reduce_cone(case, drill, dp, info)
    resid, done_iters, _ = base.residuals(case)
    res["cells"] = base.cells(case)
    res["residual"] = resid
    res["iterations"] = done_iters
    if kind == "urans":
        d = DRILLS[drill]
        area = math.pi * d * d / 4
        res = {f"steady_{k}": v for k, v in res.items() if k not in ("cells",)} | {"cells": res["cells"]}
        urans.start_from_steady(case)
        funcs = (flux_function("inletFlux", "inlet") +
                 forces_function("coneForce", ["cone"], (rho, 0, gap)))
        sysd = os.path.join(case, "system")
        with open(os.path.join(sysd, "controlDict"), "w") as fh:
            fh.write(urans.control_dict(duration, 1e-6, urans.MAX_CO, funcs))
        for f, fn in (("fvSchemes", urans.schemes), ("fvSolution", urans.solution)):
            p = os.path.join(sysd, f)
            txt = fn(open(p).read())
            with open(p, "w") as fh:
                fh.write(txt)
        base.sh(case, env, "pimpleFoam", "pimpleFoam")
        # the first third of the time lets the steady state's start decay
        res |= urans.reduce(case, area, dp, info["scale"], duration / 3)
    elif kind != "lean":
        sys.exit(f"plenum: unknown case kind {kind}")
    res["wall_s"] = round(time.time() - t0)
    for k, v in res.items():
        print(f"{k}\t{v:.6g}" if isinstance(v, float) else f"{k}\t{v}")


if __name__ == "__main__":
    main(sys.argv[1:])
