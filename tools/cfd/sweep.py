"""The resumable sweep of tools/cfd/cases.tsv (docs/cfd.md).

    python3 tools/cfd/sweep.py [run] [--only NAME[,NAME...]]   run the cases not yet done
    python3 tools/cfd/sweep.py tables                          rewrite data/ from the results
    python3 tools/cfd/sweep.py status                          list done and pending cases

With --motion before the command, the same for tools/cfd/motion/cases.tsv
(the leaning cone and the transient case; results in build/cfd/results-motion,
the table data/cfd-motion.tsv); with --nozzle, for tools/cfd/nozzle/cases.tsv
(the free jet from a top-hat exit, the reference experiment's own; results in
build/cfd/results-nozzle, the table data/cfd-nozzle.tsv, which
tools/cfd/verify.py sets beside the published centreline).

Each case runs alone (one OpenFOAM process) in build/cfd/run/NAME and, when
it finishes, writes build/cfd/results/NAME.tsv stamped with the hash of the
case files (tools/cfd/hash.sh).  A rerun skips the cases whose result
carries the current hash; an interrupted case starts again from nothing.
After each case the tables in data/ are rewritten."""
import math
import os
import subprocess
import sys
import time

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BUILD = os.environ.get("CFD_BUILD", os.path.join(ROOT, "build", "cfd"))
# the family of cases: the steady sweep (None), or one built on its case
# files, with its own directory beside tools/cfd/case/
FAMILY = next((f for f in ("motion", "nozzle") if "--" + f in sys.argv[1:]), None)
if "--motion" in sys.argv[1:] and "--nozzle" in sys.argv[1:]:
    sys.exit("usage: sweep.py takes one of --motion and --nozzle, not both")
MOTION = FAMILY == "motion"
RESULTS = os.path.join(BUILD, "results-" + FAMILY if FAMILY else "results")
RUN = os.path.join(BUILD, "run")
DATA = os.path.join(ROOT, "data")
RIM = 0.019
# the directories whose files the hash covers, copied for a run
SOURCES = ("case", FAMILY) if FAMILY else ("case",)


def case_hash():
    return subprocess.run(["sh", os.path.join(HERE, "hash.sh")] + ([FAMILY] if FAMILY else []),
                          check=True, capture_output=True, text=True).stdout.strip()


def versions():
    of = subprocess.run(["bash", "-c", ". /usr/share/openfoam/etc/bashrc >/dev/null 2>&1; "
                         "echo $WM_PROJECT_VERSION"], capture_output=True, text=True).stdout.strip()
    deb = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", "openfoam"],
                         capture_output=True, text=True).stdout.strip()
    gm = subprocess.run(["gmsh", "--version"], capture_output=True, text=True)
    return f"{of} (Debian openfoam {deb})", (gm.stdout + gm.stderr).strip()


def cases():
    out = []
    cols = None
    for line in open(os.path.join(HERE, FAMILY or "", "cases.tsv")):
        line = line.rstrip("\n")
        if not line or line.startswith("#"):
            continue
        f = line.split("\t")
        if cols is None:
            cols = f
            continue
        out.append(dict(zip(cols, f)))
    return out


def read_result(name):
    path = os.path.join(RESULTS, name + ".tsv")
    if not os.path.exists(path):
        return None
    res = {}
    for line in open(path):
        line = line.rstrip("\n")
        if line.startswith("# "):
            k, v = line[2:].split(": ", 1)
            res["#" + k] = v
        elif line:
            k, v = line.split("\t", 1)
            try:
                res[k] = float(v)
            except ValueError:
                res[k] = v
    return res


def done(name, h):
    r = read_result(name)
    return r is not None and r.get("#case_hash") == h


def atomic_write(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as fh:
        fh.write(text)
    os.replace(tmp, path)


def resolve_rho(c, h):
    """A case's rho over r_cone; 'peak' is the offset of the largest lateral
    force among the finished #32, 130 Pa, 5 mm, refine 1 cases that the fit
    uses (None while none has finished)."""
    if c["rho_over_rc"] != "peak":
        return float(c["rho_over_rc"])
    best = None
    for o in cases():
        if (o["kind"] == "cone" and o["drill"] == "32" and o["pressure_pa"] == "130" and
                o["gap_mm"] == "5" and o["refine"] == "1" and o["used_for"] == "fit" and
                o["rho_over_rc"] != "peak" and done(o["name"], h)):
            r = read_result(o["name"])
            if best is None or r["Fx_over_AdP"] > best[0]:
                best = (r["Fx_over_AdP"], float(o["rho_over_rc"]))
    return None if best is None else best[1]


def run(only=None):
    h = case_hash()
    ofv, gmv = versions()
    # run a copy of the case files, so that an edit while the sweep runs
    # never mixes into results stamped with the hash they had at its start
    import shutil
    snap = os.path.join(BUILD, "case-" + h)
    if not os.path.isdir(snap):
        if FAMILY:
            os.makedirs(snap + ".tmp", exist_ok=True)
            for d in SOURCES:
                shutil.copytree(os.path.join(HERE, d), os.path.join(snap + ".tmp", d),
                                ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        else:
            shutil.copytree(os.path.join(HERE, "case"), snap + ".tmp",
                            ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        os.replace(snap + ".tmp", snap)
    os.makedirs(RESULTS, exist_ok=True)
    os.makedirs(RUN, exist_ok=True)
    failed, waiting = set(), set()
    while True:
        # cases.tsv is read again before each case, so that cases added
        # while the sweep runs join it in their place
        todo = None
        for c in cases():
            if only and c["name"] not in only:
                continue
            if c["name"] in failed or done(c["name"], h):
                continue
            rho = resolve_rho(c, h)
            if rho is None:
                if c["name"] not in waiting:
                    print(f"cfd: {c['name']}: waits for the #32 sweep's peak", flush=True)
                    waiting.add(c["name"])
                continue
            todo = c
            break
        if todo is None:
            break
        c = todo
        print(f"cfd: {time.strftime('%H:%M:%S')} {c['name']} starts", flush=True)
        gap = float(c["gap_mm"]) * 1e-3 if c["gap_mm"] != "-" else 0.0
        args = [RUN, c["name"], c["kind"], c["drill"], c["pressure_pa"], repr(gap), repr(rho),
                c["refine"], c["iterations"]]
        runner = os.path.join(snap, "run.py")
        if MOTION:
            args += [c["lean_x_deg"], c["lean_y_deg"], c["domain"], c["duration_s"]]
            runner = os.path.join(snap, "motion", "run.py")
        elif FAMILY:
            runner = os.path.join(snap, FAMILY, "run.py")
        p = subprocess.run([sys.executable, runner] + args, capture_output=True, text=True)
        if p.returncode != 0:
            print(f"cfd: {c['name']} failed: {p.stderr.strip()}", flush=True)
            failed.add(c["name"])
            continue
        head = (f"# case_hash: {h}\n# openfoam: {ofv}\n# gmsh: {gmv}\n# name: {c['name']}\n"
                f"# kind: {c['kind']}\n# drill: {c['drill']}\n# pressure_pa: {c['pressure_pa']}\n"
                f"# gap_m: {gap!r}\n# rho_over_rc: {rho!r}\n# refine: {c['refine']}\n"
                f"# used_for: {c['used_for']}\n")
        if MOTION:
            head += "".join(f"# {k}: {c[k]}\n" for k in ("lean_x_deg", "lean_y_deg", "domain", "duration_s"))
        atomic_write(os.path.join(RESULTS, c["name"] + ".tsv"), head + p.stdout)
        print(f"cfd: {time.strftime('%H:%M:%S')} {c['name']} done", flush=True)
        tables()


def fmt(v, digits=5):
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        return f"{v:.{digits}g}"
    return str(v)


def tables():
    if MOTION:
        return motion_tables()
    if FAMILY == "nozzle":
        return nozzle_tables()
    h = case_hash()
    ofv, gmv = versions()
    os.makedirs(DATA, exist_ok=True)
    if not any(done(c["name"], h) for c in cases()):
        # a build without results (a fresh clone) keeps the committed tables
        print(f"cfd: no result in {RESULTS} carries the hash {h}: data/ kept", file=sys.stderr)
        return
    rows, mesh, verify, runs = [], [], [], []
    for c in cases():
        r = read_result(c["name"])
        if r is None or r.get("#case_hash") != h:
            continue
        runs.append((c["name"], r))
        if c["kind"] == "cone":
            rho = float(r["#rho_over_rc"])
            row = (int(c["drill"]), float(c["pressure_pa"]), float(r["#gap_m"]), rho * RIM, rho,
                   r["Fx_over_AdP"], r["Fz_over_AdP"], r["mdot_kg_s"], r["Cd"], int(r["cells"]),
                   r["residual"], c["used_for"])
            if c["refine"] == "1":
                rows.append((row, c["refine"]))
            else:
                # a later case on the same mesh at the same offset (a longer
                # run of it) replaces the earlier
                mesh = [(r, ref) for r, ref in mesh if not (ref == c["refine"] and r[:5] == row[:5])]
                mesh.append((row, c["refine"]))
        else:
            verify.append((c, r))
    head = f"""# table: one drilled hole's jet on the paper cone, computed with OpenFOAM (docs/cfd.md)
# case_hash: {h}
# case_files: tools/cfd/case/ (tools/cfd/hash.sh prints the hash)
# openfoam: {ofv}
# gmsh: {gmv}
# solver: simpleFoam, steady incompressible RANS, k-omega SST with wall functions
# domain: half (y >= 0) with the symmetry plane through the hole's and the cone's axes; forces and flow doubled
# geometry: sheet 3.175 mm thick, cone half-angle 30 deg, rim radius 19 mm, apex gap_m above the sheet, cone axis rho_m from the hole's along x
# air: density 1.225 kg/m3, kinematic viscosity 1.5e-5 m2/s
# Fx: the force on the cone along the offset, away from the hole positive; Fz: upward; pressure plus viscous, mean of the last 100 iterations
# A: the hole's area pi D^2 / 4 (drill table); dP: the plenum's gauge pressure pressure_pa
# Cd: mdot / (A sqrt(2 rho dP))
# residual: the largest initial residual of the last iteration (U, p, k, omega)
# used_for: fit (the profile's points) or check (between them, left out of the interpolation)
"""
    cols = "drill\tpressure_pa\tgap_m\trho_m\trho_over_rc\tFx/(A dP)\tFz/(A dP)\tmdot_kg_s\tCd\tcells\tresidual\tused_for\n"

    def line(row):
        d, p, g, rm, rr, fx, fz, md, cd, n, res, use = row
        return (f"{d}\t{p:g}\t{g:.4g}\t{rm:.5g}\t{rr:.4g}\t{fx:.4f}\t{fz:.4f}\t{md:.4e}\t{cd:.4f}"
                f"\t{n}\t{res:.2e}\t{use}\n")

    rows.sort(key=lambda x: x[0][:5])
    atomic_write(os.path.join(DATA, "jet-force.tsv"), head + cols + "".join(line(r) for r, _ in rows))
    mesh_rows = [(r, ref) for r, ref in mesh]
    txt = head.replace("# table: one", "# table: the mesh study, the cases of jet-force.tsv at refine 1 and these; one") + \
        "refine\t" + cols + "".join(f"{ref}\t" + line(r) for r, ref in sorted(mesh_rows, key=lambda x: float(x[1])))
    atomic_write(os.path.join(DATA, "cfd-mesh.tsv"), txt)
    vt = (f"# table: the verification cases (docs/cfd.md), axisymmetric on a 5 deg wedge\n"
          f"# case_hash: {h}\n# openfoam: {ofv}\n"
          f"# rerun: make cfd-verify (python3 tools/cfd/sweep.py run --only NAME)\n"
          "case\tkind\tdrill\tpressure_pa\tquantity\tvalue\n")
    for c, r in verify:
        for k, v in r.items():
            if k.startswith("#"):
                continue
            vt += f"{c['name']}\t{c['kind']}\t{c['drill']}\t{c['pressure_pa']}\t{k}\t{fmt(v)}\n"
    atomic_write(os.path.join(DATA, "cfd-verify.tsv"), vt)
    rt = (f"# table: each finished case's run (build/cfd/results/NAME.tsv)\n# case_hash: {h}\n"
          "case\tcells\titerations\twall_s\tresidual\tFx_sd_last100_over_AdP\n")
    for name, r in runs:
        rt += (f"{name}\t{int(r['cells'])}\t{int(r['iterations'])}\t{int(r['wall_s'])}\t"
               f"{r['residual']:.2e}\t{fmt(r.get('Fx_sd_last100_over_AdP', '-'), 3)}\n")
    atomic_write(os.path.join(DATA, "cfd-runs.tsv"), rt)
    if verify:
        subprocess.run([sys.executable, os.path.join(HERE, "verify.py")], check=True,
                       stdout=subprocess.DEVNULL)


def motion_tables():
    """data/cfd-motion.tsv: one row per finished case and quantity."""
    h = case_hash()
    if not any(done(c["name"], h) for c in cases()):
        print(f"cfd: no result in {RESULTS} carries the hash {h}: data/ kept", file=sys.stderr)
        return
    ofv, gmv = versions()
    txt = f"""# table: the leaning cone and the transient case (docs/cfd.md, docs/driven.md)
# case_hash: {h}
# case_files: tools/cfd/case/ and tools/cfd/motion/ (tools/cfd/hash.sh motion prints the hash)
# openfoam: {ofv}
# gmsh: {gmv}
# lean_x_deg: the cone's axis turned about its apex in the offset's plane, positive tipping the rim away from the hole
# lean_y_deg: turned across the offset, positive tipping the rim toward +y; domain full: no symmetry plane
#   (Fy, across the offset, only there: on the half domain the mirror image cancels it)
# forces over A dP as in data/jet-force.tsv (Fy across the offset); urans: pimpleFoam from the steady solution,
#   statistics over the last two thirds of duration_s (mean, rms about it, the dominant frequency of the Hann-windowed force)
# rerun: python3 tools/cfd/sweep.py --motion run [--only NAME]
case\tkind\tdrill\tpressure_pa\trho_over_rc\trefine\tlean_x_deg\tlean_y_deg\tdomain\tquantity\tvalue
"""
    for c in cases():
        r = read_result(c["name"])
        if r is None or r.get("#case_hash") != h:
            continue
        for k, v in r.items():
            # on the half domain the y force is the half cone's, which its
            # mirror image cancels
            if k.startswith("#") or (c["domain"] == "half" and k.startswith("Fy")):
                continue
            txt += (f"{c['name']}\t{c['kind']}\t{c['drill']}\t{c['pressure_pa']}\t{float(r['#rho_over_rc']):.4g}"
                    f"\t{c['refine']}\t{c['lean_x_deg']}\t{c['lean_y_deg']}\t{c['domain']}\t{k}\t{fmt(v, 6)}\n")
    os.makedirs(DATA, exist_ok=True)
    atomic_write(os.path.join(DATA, "cfd-motion.tsv"), txt)


def nozzle_tables():
    """data/cfd-nozzle.tsv: one row per finished case and quantity, in the
    columns of data/cfd-verify.tsv; then tools/cfd/verify.py."""
    h = case_hash()
    if not any(done(c["name"], h) for c in cases()):
        print(f"cfd: no result in {RESULTS} carries the hash {h}: data/ kept", file=sys.stderr)
        return
    ofv, _ = versions()
    txt = (f"# table: the free jet from a top-hat exit (docs/cfd.md), axisymmetric on a 5 deg wedge\n"
           f"# case_hash: {h}\n# case_files: tools/cfd/case/ and tools/cfd/nozzle/ (tools/cfd/hash.sh nozzle prints the hash)\n"
           f"# openfoam: {ofv}\n"
           f"# rerun: python3 tools/cfd/sweep.py --nozzle run [--only NAME]\n"
           "case\tkind\tdrill\tpressure_pa\tquantity\tvalue\n")
    for c in cases():
        r = read_result(c["name"])
        if r is None or r.get("#case_hash") != h:
            continue
        for k, v in r.items():
            if not k.startswith("#"):
                txt += f"{c['name']}\t{c['kind']}\t{c['drill']}\t{c['pressure_pa']}\t{k}\t{fmt(v)}\n"
    os.makedirs(DATA, exist_ok=True)
    atomic_write(os.path.join(DATA, "cfd-nozzle.tsv"), txt)
    subprocess.run([sys.executable, os.path.join(HERE, "verify.py")], check=True, stdout=subprocess.DEVNULL)


def status():
    h = case_hash()
    for c in cases():
        r = read_result(c["name"])
        st = "done" if r and r.get("#case_hash") == h else ("stale" if r else "pending")
        print(f"{c['name']}\t{st}")


def main(argv):
    argv = [a for a in argv if a not in ("--motion", "--nozzle")]
    cmd = argv[0] if argv else "run"
    only = None
    if "--only" in argv:
        only = set(argv[argv.index("--only") + 1].split(","))
    if cmd == "run":
        run(only)
    elif cmd == "tables":
        tables()
    elif cmd == "status":
        status()
    else:
        sys.exit("usage: sweep.py [--motion|--nozzle] [run [--only NAME,...]|tables|status]")


if __name__ == "__main__":
    main(sys.argv[1:])
