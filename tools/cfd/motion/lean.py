"""The cone leaning, and the whole domain: the 3D case of
tools/cfd/case/cone.py with the cone turned about its apex and, for a lean
across the offset (or the transient case), meshed on both sides of y = 0
with no symmetry plane.

lean_x (degrees) turns the cone's axis in the plane of the offset: positive
tips the rim toward +x, away from the hole.  lean_y turns it across the
offset: positive tips the rim toward +y.  The geometry script is cone.py's,
edited at named lines (each edit must find its line exactly once), so that
an upright half case here is byte for byte the steady sweep's."""
import math

import cone


def sub1(text, old, new):
    n = text.count(old)
    if n != 1:
        raise ValueError(f"cone.geo: {old!r} occurs {n} times, not once")
    return text.replace(old, new)


def axis(lean_x, lean_y):
    """The unit vector from the apex along the cone's axis."""
    ax, ay = math.radians(lean_x), math.radians(lean_y)
    # turn by lean_x about +y, then by lean_y about -x
    v = (math.sin(ax), 0.0, math.cos(ax))
    return (v[0], v[2] * math.sin(ay), v[2] * math.cos(ay))


def geo(d, gap, rho, refine=1.0, lean_x=0.0, lean_y=0.0, full=False):
    text = cone.geo(d, gap, rho, refine)
    if not (lean_x or lean_y or full):
        return text
    mm = 1e3
    g, rh, rc = gap * mm, rho * mm, cone.RIM * mm
    hc = rc / math.tan(math.radians(cone.HALF_ANGLE))
    lines = text.split("\n")
    cone_line = next(l for l in lines if l.startswith("Cone(4) = "))
    turn = ""
    if lean_x:
        turn += f"Rotate {{{{0, 1, 0}}, {{{rh}, 0, {g}}}, {math.radians(lean_x)!r}}} {{ Volume{{4}}; }}\n"
    if lean_y:
        turn += f"Rotate {{{{-1, 0, 0}}, {{{rh}, 0, {g}}}, {math.radians(lean_y)!r}}} {{ Volume{{4}}; }}\n"
    text = sub1(text, cone_line + "\n", cone_line + "\n" + turn)
    # the cone's faces: inside the box round the turned cone
    a = axis(lean_x, lean_y)
    c = (rh + hc * a[0], hc * a[1], g + hc * a[2])
    ext = [rc * math.sqrt(max(0.0, 1 - a[i] ** 2)) for i in range(3)]
    apex = (rh, 0.0, g)
    lo = [min(apex[i], c[i] - ext[i]) - 0.01 for i in range(3)]
    hi = [max(apex[i], c[i] + ext[i]) + 0.01 for i in range(3)]
    old = next(l for l in text.split("\n") if l.startswith("  ElseIf (bb(2) > ") and "bb(3) <" in l and "bb(4) <" in l)
    new = (f"  ElseIf (bb(0) > {lo[0]:.6g} && bb(1) > {lo[1]:.6g} && bb(2) > {lo[2]:.6g} && "
           f"bb(3) < {hi[0]:.6g} && bb(4) < {hi[1]:.6g} && bb(5) < {hi[2]:.6g})")
    text = sub1(text, old, new)
    if full:
        for l in text.split("\n"):
            if l.startswith("Box(1) = ") or l.startswith("Box(3) = ") or l.startswith("Box(5) = "):
                f = l[l.index("{") + 1:l.rindex("}")].split(",")
                y0, w = float(f[1]), float(f[4])
                f[1], f[4] = f" {-w if y0 == 0 else y0 - w:g}", f" {2 * w:g}"
                text = sub1(text, l, l[:l.index("{") + 1] + ",".join(f) + l[l.rindex("}"):])
        text = sub1(text, 'Physical Surface("symmetry") = sym();\n', "")
        text = sub1(text, "  If (bb(4) < 0.0001)\n    sym() += ss(i);\n  ElseIf (bb(0) > ", "  If (bb(0) > ")
    return text


def write_case(case, drill, dp, gap, rho, refine=1.0, iters=800, lean_x=0.0, lean_y=0.0, full=False):
    """cone.write_case, then the turned or whole geometry in place of its
    cone.geo (and no symmetry patch on the whole domain)."""
    import os
    from foam import DRILLS, write_common, control_dict, flux_function, forces_function
    info = cone.write_case(case, drill, dp, gap, rho, refine=refine, iters=iters)
    with open(os.path.join(case, "cone.geo"), "w") as fh:
        fh.write(geo(DRILLS[drill], gap, rho, refine, lean_x, lean_y, full))
    if full:
        roles = {"cone": "wall", "sheet": "wall", "inlet": "inlet", "atmosphere": "atmosphere"}
        funcs = (flux_function("inletFlux", "inlet") +
                 forces_function("coneForce", ["cone"], (rho, 0, gap)))
        write_common(case, dp, roles, control_dict(iters, funcs))
        info["scale"] = 1.0
    return info
