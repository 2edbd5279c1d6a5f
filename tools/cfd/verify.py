"""The verification checks of docs/cfd.md: each computed number of
data/cfd-verify.tsv set beside its published value, written to
data/cfd-checks.tsv (python3 tools/cfd/verify.py; `make cfd-tables` runs it);
`python3 tools/cfd/verify.py --markdown` prints them as docs/cfd.md's table.

The references, and where each comes from (docs/cfd.md cites them in full):
- Cd of a thick-edged hole at high Reynolds number against its L/D:
  Idel'chik's table (0.61 at L/D 0.3, 0.68 at 0.67, 0.76 at 1.0, 0.81 at 2),
  linear between its points, with the Reynolds-number term of Lichtarowicz,
  Duggins and Markland (1965): 1/Cd = 1/Cd_u + 20 (1 + 2.25 L/D) / Re
  - 0.005 (L/D) / (1 + 7.5 log10(0.00015 Re)^2), Re the ideal jet's.
- the far jet: Pope, Turbulent Flows, table 5.1 (Hussein, Capp and George
  1994): spreading rate S = 0.094, decay constant B = 5.8.
- the near jet: Mi, Xu and Zhou, Phys. Fluids 25 (2013) 075101, fig. 5(a),
  the centreline U_c/U_0 of a smooth-contraction air jet with a top-hat
  exit, read off the figure (to 3-5 %): at Re 4050 1.0, 1.0, 0.89, 0.69,
  0.52 at x/D 2, 4, 6, 8, 10; at Re 20 100 0.98, 0.98, 0.85, 0.70, 0.60.
  The nearest published data found to a short drilled hole at Re 2400-3700
  (130 Pa) and 9700 (1500 Pa), not the same exit: within 15 % is asked.
  The same figure against the jet computed from the reference's own exit,
  a top-hat at Re 4050 and 20 100 (data/cfd-nozzle.tsv, tools/cfd/nozzle/):
  that check tests the closure and the mesh, the other adds the exit.
- the impinging plate: its force equals the momentum flux through the
  plane just above the sheet (the control volume's balance), and the free
  jet's momentum flux near the hole.
No constant here is fitted to the CFD."""
import math
import os
import sys

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(HERE, "case"))
from foam import DRILLS, SHEET, RHO, NU  # noqa: E402

# Mi, Xu and Zhou (2013), fig. 5(a): U_c/U_0 at x/D 2, 4, 6, 8, 10.
NEAR = {4050: {2: 1.0, 4: 1.0, 6: 0.89, 8: 0.69, 10: 0.52},
        20100: {2: 0.98, 4: 0.98, 6: 0.85, 8: 0.70, 10: 0.60}}
IDELCHIK = [(0.0, 0.61), (0.3, 0.61), (0.67, 0.68), (1.0, 0.76), (2.0, 0.81)]


def cd_reference(drill, dp):
    d = DRILLS[drill]
    ld = SHEET / d
    cdu = None
    for (x0, y0), (x1, y1) in zip(IDELCHIK, IDELCHIK[1:]):
        if x0 <= ld <= x1:
            cdu = y0 + (y1 - y0) * (ld - x0) / (x1 - x0)
    re = math.sqrt(2 * dp / RHO) * d / NU
    inv = 1 / cdu + 20 * (1 + 2.25 * ld) / re - 0.005 * ld / (1 + 7.5 * math.log10(0.00015 * re) ** 2)
    return ld, re, cdu, 1 / inv


def near_field(row, c, q, ref_re, label, source):
    """A free jet's near field: its centreline at x/D 2-10 against Mi, Xu
    and Zhou's at Re ref_re, where its potential core ends, and its momentum
    flux.  Past x/D 5 a settled free jet conserves its momentum flux and
    its centreline only decays; a jet whose momentum flux changes by more
    than 10 % between x/D 5 and 10, or whose centreline rises by more than
    1 % from one station to the next there, has not settled in its
    iterations, and its centreline gets no verdict."""
    m5, m10 = q.get("M_over_AdP_x5"), q.get("M_over_AdP_x10")
    settled = m5 is None or m10 is None or abs(m10 / m5 - 1) <= 0.10
    far = [q[f"Uc_over_U0_x{x}"] for x in (5, 6, 8, 10) if f"Uc_over_U0_x{x}" in q]
    settled = settled and all(b <= a * 1.01 for a, b in zip(far, far[1:]))
    for x in (2, 4, 6, 8, 10):
        k = f"Uc_over_U0_x{x}"
        if k in q:
            ref = NEAR[ref_re][x]
            row(f"{label}centreline U_c/U_0 at x/D {x}, relative to the reference", c, q[k], f"{ref:.2f}",
                f"Mi, Xu and Zhou 2013 fig. 5(a), Re {ref_re}, {source}", 0.15, q[k] / ref - 1, settled)
    # the potential core's end: the last fall of U_c through 0.95 U_0
    # between the sampled stations (U_0 the fastest within 2 D)
    pts = [(x, q[f"Uc_over_U0_x{x}"]) for x in (2, 3, 4, 5, 6, 8, 10, 15) if f"Uc_over_U0_x{x}" in q]
    end = None
    for (x0, u0), (x1, u1) in zip(pts, pts[1:]):
        if u0 >= 0.95 > u1:
            end = x0 + (u0 - 0.95) / (u0 - u1) * (x1 - x0)
    if end is not None:
        row(f"{label}potential core, x/D where U_c last falls through 0.95 U_0", c, end, "-",
            "computed only (docs/cfd.md)", "-", 0.0)
    for x in (1, 5, 10):
        k = f"M_over_AdP_x{x}"
        if k in q:
            row(f"{label}momentum flux M/(A dP) at x/D {x}", c, q[k], "-", "its conservation along the jet",
                "-", 0.0)


def read_results(path):
    """A results table of data/ (cfd-verify.tsv, cfd-nozzle.tsv): its
    case hash, and (case, quantity) -> (kind, drill, pressure, value)."""
    vals, h = {}, ""
    for line in open(path):
        if line.startswith("# case_hash: "):
            h = line.split(": ", 1)[1].strip()
        if line.startswith("#") or line.startswith("case\t"):
            continue
        name, kind, drill, p, q, v = line.rstrip("\n").split("\t")
        vals[(name, q)] = (kind, int(drill), float(p), float(v))
    return h, vals


def main():
    h, vals = read_results(os.path.join(ROOT, "data", "cfd-verify.tsv"))
    rows = []

    def row(check, case, computed, reference, source, limit, diff, settled=True):
        ok = "-" if limit == "-" else ("yes" if abs(diff) <= limit else "no")
        if not settled:
            ok = "unsettled"
        rows.append(f"{check}\t{case}\t{computed:.4g}\t{reference}\t{diff:+.4g}\t{limit}\t{ok}\t{source}\n")

    cases = sorted({k[0] for k in vals})
    for c in cases:
        kind, drill, p, _ = vals[(c, "Cd")]
        ld, re, cdu, ref = cd_reference(drill, p)
        cd = vals[(c, "Cd")][3]
        row(f"Cd #{drill} L/D {ld:.2f} Re {re:.0f}", c, cd, f"{ref:.3f}",
            f"Idelchik thick-edged orifice {cdu:.3f} at L/D {ld:.2f}, Lichtarowicz et al. Re term",
            0.05, cd - ref)
        if kind == "free":
            if (c, "spreading_S") in vals and c.startswith("v-far"):
                s = vals[(c, "spreading_S")][3]
                row("far jet spreading rate dr_1/2/dx, x/D 30-70", c, s, "0.094",
                    "Pope table 5.1 (Hussein et al. 1994); k-epsilon-type closures expect 0.11-0.12",
                    "-", s - 0.094)
                # the same over x/D 10-30, before the jet nears the
                # domain's side (25 D across): r_1/2 and U_0/U_c fitted
                # by least squares over the stations there
                def fit(pts):
                    n = len(pts)
                    mx = sum(x for x, _ in pts) / n
                    my = sum(y for _, y in pts) / n
                    return (sum((x - mx) * (y - my) for x, y in pts) /
                            sum((x - mx) ** 2 for x, _ in pts))
                near = [(x, vals[(c, f"r_half_D_x{x}")][3]) for x in (10, 20, 30)
                        if (c, f"r_half_D_x{x}") in vals]
                if len(near) == 3:
                    s2 = fit(near)
                    row("far jet spreading rate dr_1/2/dx, x/D 10-30", c, s2, "0.094",
                        "Pope table 5.1 (Hussein et al. 1994); k-epsilon-type closures expect 0.11-0.12",
                        "-", s2 - 0.094)
                dec = [(x, 1 / vals[(c, f"Uc_over_U0_x{x}")][3]) for x in (15, 20, 30)
                       if (c, f"Uc_over_U0_x{x}") in vals]
                if len(dec) == 3:
                    b2 = 1 / fit(dec)
                    row("far jet decay constant B, x/D 15-30", c, b2, "5.8",
                        "Pope table 5.1 (Hussein et al. 1994)", "-", b2 - 5.8)
                b = vals[(c, "decay_B")][3]
                row("far jet decay constant B, x/D 30-70", c, b, "5.8", "Pope table 5.1 (Hussein et al. 1994)",
                    "-", b - 5.8)
            # the low-Re curve for the 130 Pa jets, the high-Re one for 1500 Pa
            near_field(row, c, {q: v[3] for (n, q), v in vals.items() if n == c},
                       4050 if p < 500 else 20100, "", "smooth contraction (read to 3-5 %)")
        else:
            f = vals[(c, "F_plate_over_AdP")][3]
            m = vals[(c, "M_exit_plane_over_AdP")][3]
            row("plate force over the momentum flux above the sheet", c, f / m, "1", "control-volume balance",
                0.05, f / m - 1)
            free = c.replace("v-plate", "v-free")
            if (free, "M_over_AdP_x1") in vals:
                mf = vals[(free, "M_over_AdP_x1")][3]
                row("plate force over the free jet's momentum flux at x/D 1", c, f / mf, "1",
                    f"{free}'s M at x/D 1", 0.05, f / mf - 1)
            ps = vals[(c, "p_stag_over_dP")][3]
            row("stagnation pressure on the plate over dP", c, ps, "-", "the jet's core reaches the plate at H/D 2",
                "-", 0.0)
    # the top-hat exit of the reference experiment (tools/cfd/nozzle/)
    nh = "-"
    npath = os.path.join(ROOT, "data", "cfd-nozzle.tsv")
    if os.path.exists(npath):
        nh, nv = read_results(npath)
        for c in sorted({k[0] for k in nv}):
            q = {k: v[3] for (n, k), v in nv.items() if n == c}
            re_ = q["Re_ideal"]
            near_field(row, c, q, min(NEAR, key=lambda r: abs(math.log(r / re_))), "top-hat exit: ",
                       f"smooth contraction; computed at Re {re_:.0f} from its top-hat exit")
    out = (f"# table: the verification checks (docs/cfd.md), from data/cfd-verify.tsv and data/cfd-nozzle.tsv by tools/cfd/verify.py\n"
           f"# case_hash: {h}\n# nozzle_hash: {nh}\n"
           "check\tcase\tcomputed\treference\tdifference\tlimit\twithin\tsource\n" + "".join(rows))
    tmp = os.path.join(ROOT, "data", "cfd-checks.tsv.tmp")
    open(tmp, "w").write(out)
    os.replace(tmp, os.path.join(ROOT, "data", "cfd-checks.tsv"))
    sys.stdout.write(out)


def markdown():
    """docs/cfd.md's table of the checks, from data/cfd-checks.tsv."""
    out = "| check | case | computed | reference | verdict |\n|---|---|---|---|---|\n"
    for line in open(os.path.join(ROOT, "data", "cfd-checks.tsv")):
        if line.startswith("#") or line.startswith("check\t"):
            continue
        check, case, computed, reference, diff, limit, ok, _ = line.rstrip("\n").split("\t")
        if ok == "unsettled":
            verdict = "none: the jet had not settled"
        elif limit == "-":
            verdict = "computed only" if reference == "-" else f"reported ({diff})"
        else:
            rel = "relative " if "relative to the reference" in check else ""
            verdict = f"{'within' if ok == 'yes' else 'outside'} {limit} ({rel}{diff})"
        out += f"| {check} | `{case}` | {computed} | {reference} | {verdict} |\n"
    return out


if __name__ == "__main__":
    if sys.argv[1:] == ["--markdown"]:
        sys.stdout.write(markdown())
    else:
        main()
