"""The control-volume estimate's push against the computed one, at every
computed offset of data/jet-force.tsv (gap 5 mm, PLENUM_CONE_GAP):

    python3 tools/cfd/compare.py [C]

The estimate, which the physical model took before it took the computed
profile (docs/physics.md, "Where the control-volume estimate was right,
and where wrong"), pushes C A dP phi(rho) away from the hole, phi the
finite jet's share: over the apex t (2 - t), t = rho / w_apex; across the
rim the smoothstep 1 - u^2 (3 - 2 u), u = (rho - (r_cone - w_rim)) /
(2 w_rim); the widths 1.2 (r0 + 0.094 z) at the apex's height and at the
rim's (the driven model's jet widths, jet_widths in src/sim/model.c).  C
defaults to that estimate's 0.509.  Prints, per drill and pressure, each offset's
computed and modelled Fx / (A dP), their difference, and the mean and
largest absolute difference over the plateau (0.13 to 0.65 r_cone), the
rim (0.78 to 1.3) and the apex (below 0.13)."""
import math
import os
import sys

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(HERE, "case"))
from foam import DRILLS  # noqa: E402
from cone import RIM  # noqa: E402
import cone  # noqa: E402

HALF_ANGLE = math.radians(cone.HALF_ANGLE)
GAP = 0.005     # m, PLENUM_CONE_GAP
SPREAD = 0.094  # PLENUM_JET_SPREAD (Pope's round-jet spreading rate)


def share(dia, rho):
    r0 = dia / 2
    wa = 1.2 * (r0 + SPREAD * GAP)
    wr = 1.2 * (r0 + SPREAD * (GAP + RIM / math.tan(HALF_ANGLE)))
    t = rho / wa
    apex = t * (2 - t) if t < 1 else 1.0
    u = (rho - (RIM - wr)) / (2 * wr)
    rim = 1.0 if u <= 0 else (0.0 if u >= 1 else 1 - u * u * (3 - 2 * u))
    return apex * rim


def main(argv):
    c = float(argv[0]) if argv else 0.509
    rows = {}
    for line in open(os.path.join(ROOT, "data", "jet-force.tsv")):
        if line.startswith("#") or line.startswith("drill"):
            continue
        f = line.rstrip("\n").split("\t")
        if float(f[2]) != GAP:
            continue
        rows.setdefault((int(f[0]), float(f[1])), []).append((float(f[4]), float(f[3]), float(f[5]), f[11]))
    for (drill, dp), pts in sorted(rows.items()):
        print(f"#{drill} {dp:g} Pa, C {c}:")
        print("  rho/r_cone  rho (mm)  computed  model    model - computed  used for")
        zones = {"apex": [], "plateau": [], "rim": []}
        for x, rho, fx, used in sorted(pts):
            m = c * share(DRILLS[drill], rho)
            zone = "apex" if x < 0.13 else ("plateau" if x <= 0.65 else "rim")
            if x > 0:
                zones[zone].append(m - fx)
            print(f"  {x:10.2f}  {rho * 1e3:8.2f}  {fx:8.4f}  {m:7.4f}  {m - fx:+16.4f}  {used}")
        for z, d in zones.items():
            if d:
                print(f"  {z}: mean difference {sum(d) / len(d):+.4f}, largest {max(d, key=abs):+.4f} "
                      f"over {len(d)} offsets")


if __name__ == "__main__":
    main(sys.argv[1:])
