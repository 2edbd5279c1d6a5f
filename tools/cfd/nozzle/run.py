"""Builds, meshes, solves and reduces one case of tools/cfd/nozzle/cases.tsv:
the free jet from a top-hat exit, the reference experiment of the
near-field check (docs/cfd.md).

    python3 tools/cfd/nozzle/run.py RUNDIR NAME KIND DRILL PRESSURE GAP RHO_OVER_RC REFINE ITERATIONS

The mesh is the free jet's of tools/cfd/case/axisym.py with the plenum cut
away: the hole becomes a straight duct, one sheet thick, fed with a uniform
flow at total pressure P across its whole entrance (no sharp inlet edge, so
no separation and no vena contracta: a top-hat exit with a thin boundary
layer, as from a smooth contraction).  Everything else (the air above, the
sheet, the closure, the schemes, the entering turbulence) is the drilled
hole's case.  KIND is free.  Prints `key<TAB>value` lines on stdout as
tools/cfd/case/run.py does."""
import os
import shutil
import sys
import time

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.join(os.path.dirname(HERE), "case")
sys.path.insert(0, CASE)

import axisym  # noqa: E402
import run as base  # noqa: E402
from foam import SHEET, header  # noqa: E402


def topo_set(case):
    """The cellSet 'duct': every cell at or above the sheet's underside."""
    with open(os.path.join(case, "system", "topoSetDict"), "w") as fh:
        fh.write(header("dictionary", "topoSetDict") + f"""
actions
(
    {{
        name    duct;
        type    cellSet;
        action  new;
        source  boxToCell;
        box     (-1 -1 {-SHEET * 0.999:.9g}) (1 1 1);
    }}
);
""")


def main(argv):
    rundir, name, kind, drill, dp, _gap, _rho, refine, iters = argv
    if kind != "free":
        sys.exit(f"plenum: a nozzle case is a free jet, not {kind}")
    drill, dp, refine, iters = int(drill), float(dp), float(refine), int(iters)
    case = os.path.join(rundir, name)
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(case)
    env = base.foam_env()
    t0 = time.time()
    info = axisym.write_case(case, "free", drill, dp, refine=refine, iters=iters)
    base.sh(case, env, "blockMesh", "blockMesh")
    topo_set(case)
    base.sh(case, env, "topoSet", "topoSet")
    # the faces the cut exposes, the duct's entrance, join the inlet (whose
    # old faces go with the plenum's cells); the plenum's walls go too
    base.sh(case, env, "subsetMesh", "subsetMesh", "-overwrite", "-patch", "inlet", "duct")
    # the fields again, on the cut mesh, with the same boundary conditions
    info = axisym.write_case(case, "free", drill, dp, refine=refine, iters=iters)
    shutil.rmtree(os.path.join(case, "constant", "polyMesh", "sets"), ignore_errors=True)
    base.sh(case, env, "checkMesh", "checkMesh")
    base.sh(case, env, "simpleFoam", "simpleFoam")
    res = base.reduce_axisym(case, "free", drill, dp, info)
    resid, iters, _ = base.residuals(case)
    res["cells"] = base.cells(case)
    res["residual"] = resid
    res["iterations"] = iters
    res["wall_s"] = round(time.time() - t0)
    for k, v in res.items():
        print(f"{k}\t{v:.6g}" if isinstance(v, float) else f"{k}\t{v}")


if __name__ == "__main__":
    main(sys.argv[1:])
