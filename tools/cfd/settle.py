"""The jet coefficient C as `plenum calibrate` measures it, from the
computed profile: the tip settles at the deflection d where the pendulum's
pull balances the jet's push, k d = F(d) = f(d / r_cone) A dP, and C is
k d / (A dP) = f(d / r_cone) there.

    python3 tools/cfd/settle.py [K_N_PER_M]

reads data/jet-force.tsv (the rows used_for fit), interpolates each
profile f(rho / r_cone) = Fx / (A dP) by a monotone cubic (Fritsch and
Carlson 1980) through the computed points with F(0) = 0, and prints, per
drill and pressure, the settled deflection and C.  K defaults to the
default design's stiffness, (m_rod / 2 + m_tip) g / L = 0.1322 N/m
(docs/physics.md).  It also prints each check row beside the
interpolation's value there, and the mesh study of data/cfd-mesh.tsv: the
lateral force on the three meshes at one offset, the change between the
finest two, and a Richardson estimate of the finest one's error."""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
RIM = 0.019
IN2M = 0.0254
DRILLS = {40: 0.098 * IN2M, 32: 0.116 * IN2M, 25: 0.1495 * IN2M}


def pchip(xs, ys):
    n = len(xs)
    h = [xs[i + 1] - xs[i] for i in range(n - 1)]
    dl = [(ys[i + 1] - ys[i]) / h[i] for i in range(n - 1)]
    m = [0.0] * n
    m[0], m[-1] = dl[0], dl[-1]
    for i in range(1, n - 1):
        if dl[i - 1] * dl[i] <= 0:
            m[i] = 0.0
        else:
            w1, w2 = 2 * h[i] + h[i - 1], h[i] + 2 * h[i - 1]
            m[i] = (w1 + w2) / (w1 / dl[i - 1] + w2 / dl[i])

    def f(x):
        if x <= xs[0]:
            return ys[0]
        if x >= xs[-1]:
            return ys[-1]
        i = max(j for j in range(n - 1) if xs[j] <= x)
        t = (x - xs[i]) / h[i]
        h00, h10 = 2 * t ** 3 - 3 * t ** 2 + 1, t ** 3 - 2 * t ** 2 + t
        h01, h11 = -2 * t ** 3 + 3 * t ** 2, t ** 3 - t ** 2
        return h00 * ys[i] + h10 * h[i] * m[i] + h01 * ys[i + 1] + h11 * h[i] * m[i + 1]
    return f


def main(argv):
    k = float(argv[0]) if argv else 0.1322
    prof, checks = {}, []
    for line in open(os.path.join(ROOT, "data", "jet-force.tsv")):
        if line.startswith("#") or line.startswith("drill"):
            continue
        f = line.rstrip("\n").split("\t")
        if float(f[2]) != 0.005:
            continue
        key = (int(f[0]), float(f[1]))
        if f[11] == "fit":
            prof.setdefault(key, {})[float(f[4])] = float(f[5])
        else:
            checks.append((key, float(f[4]), float(f[5])))
    for (drill, dp), pts in sorted(prof.items()):
        # F(0) = 0 by symmetry (the computed centred case is within its noise of it)
        pts[0.0] = 0.0
        xs = sorted(pts)
        fx = pchip(xs, [pts[x] for x in xs])
        d = DRILLS[drill]
        adp = math.pi * d * d / 4 * dp
        # k r_c u = f(u) A dP: the first crossing from u = 0
        g = lambda u: fx(u) * adp - k * RIM * u  # noqa: E731
        u, step, root = 1e-6, 1e-3, None
        while u < xs[-1]:
            if g(u) > 0 >= g(u + step):
                lo, hi = u, u + step
                for _ in range(60):
                    mid = 0.5 * (lo + hi)
                    lo, hi = (mid, hi) if g(mid) > 0 else (lo, mid)
                root = 0.5 * (lo + hi)
                break
            u += step
        pts_s = " ".join(f"{x:.2f}:{pts[x]:.3f}" for x in xs)
        if root is None:
            print(f"#{drill} {dp:g} Pa: no balance inside the computed range (points {pts_s})")
        else:
            print(f"#{drill} {dp:g} Pa: settles at {root * RIM * 1e3:.2f} mm (rho/r_cone {root:.3f}), "
                  f"C = {fx(root):.3f} (k = {k} N/m; points {pts_s})")
        for key, x, v in checks:
            if key == (drill, dp):
                print(f"  check rho/r_cone {x:.2f}: computed {v:.4f}, interpolated {fx(x):.4f}, "
                      f"difference {fx(x) - v:+.4f}")


def mesh_study():
    ref = {}
    for line in open(os.path.join(ROOT, "data", "jet-force.tsv")):
        if line.startswith("#") or line.startswith("drill"):
            continue
        f = line.rstrip("\n").split("\t")
        ref[(f[0], f[1], f[2], f[4])] = (1.0, float(f[5]))
    # each mesh's iterative unsteadiness: the standard deviation of the
    # force over its last 100 iterations (data/cfd-runs.tsv), by cell count
    noise = {}
    for line in open(os.path.join(ROOT, "data", "cfd-runs.tsv")):
        f = line.rstrip("\n").split("\t")
        if len(f) == 6 and f[0].startswith("c") and f[5] not in ("-", "Fx_sd_last100_over_AdP"):
            noise[f[1]] = float(f[5])
    cells = {}
    for line in open(os.path.join(ROOT, "data", "jet-force.tsv")):
        if not (line.startswith("#") or line.startswith("drill")):
            f = line.rstrip("\n").split("\t")
            cells[(f[0], f[1], f[2], f[4], 1.0)] = f[9]
    study = {}
    for line in open(os.path.join(ROOT, "data", "cfd-mesh.tsv")):
        if line.startswith("#") or line.startswith("refine"):
            continue
        f = line.rstrip("\n").split("\t")
        key = (f[1], f[2], f[3], f[5])
        study.setdefault(key, []).append((float(f[0]), float(f[6])))
        cells[key + (float(f[0]),)] = f[10]
    for key, pts in sorted(study.items()):
        if key in ref:
            pts.append(ref[key])
        pts.sort()
        desc = f"#{key[0]} {key[1]} Pa gap {float(key[2]) * 1e3:g} mm rho/r_cone {key[3]}"
        txt = ", ".join(f"refine {r:g}: {v:.4f}" for r, v in pts)
        print(f"mesh study {desc}: {txt}")
        if len(pts) >= 2:
            (r2, f2), (r3, f3) = pts[-2], pts[-1]
            print(f"  finest two differ by {100 * (f3 - f2) / f3:+.2f} %")
            one = [v for r, v in pts if r == 1.0]
            if one and r3 != 1.0:
                print(f"  the table's mesh (refine 1) lies {100 * (one[0] - f3) / f3:+.2f} % from the finest")
        if len(pts) >= 3:
            (r1, f1), (r2, f2), (r3, f3) = pts[-3:]
            ratio = math.sqrt((r2 / r1) * (r3 / r2))
            if (f2 - f1) * (f3 - f2) > 0 and abs(f3 - f2) < abs(f2 - f1):
                order = math.log(abs((f2 - f1) / (f3 - f2))) / math.log(ratio)
                # an observed order above the schemes' formal one (second
                # order at most: limitedLinearV for U, upwind for k and
                # omega) says the finest change is below what the order
                # can resolve; the estimate then takes the formal order
                # (Roache's practice for the grid convergence index)
                p = min(order, 2.0)
                err = (f3 - f2) / (ratio ** p - 1)
                print(f"  Richardson: observed order {order:.2f}"
                      + (" (above the formal 2, so 2 is used)" if order > 2 else "")
                      + f", the finest mesh's error {err:+.4f} ({100 * err / f3:+.2f} %), "
                      f"extrapolated {f3 + err:.4f}; with the safety factor 1.25, GCI {125 * abs(err / f3):.2f} %")
            elif (f2 - f1) * (f3 - f2) > 0:
                print(f"  Richardson: does not apply, the change grows from {f2 - f1:+.4f} to "
                      f"{f3 - f2:+.4f} as the mesh is refined (not yet in the asymptotic range)")
            else:
                print("  Richardson: the changes alternate in sign (no monotone convergence), "
                      f"error bounded by the largest change, {max(abs(f2 - f1), abs(f3 - f2)):.4f}")
            sd = [noise.get(cells.get(key + (r,))) for r in (r2, r3)]
            if None not in sd and abs(f3 - f2) <= max(sd):
                print(f"  the finest two differ by {abs(f3 - f2):.4f}, within their forces' own unsteadiness "
                      f"over the last 100 iterations ({sd[0]:.4f} and {sd[1]:.4f}): they agree to the "
                      "iterative noise, and no order of convergence can be observed from them")


if __name__ == "__main__":
    main(sys.argv[1:])
    mesh_study()
