"""The transient case: pimpleFoam (incompressible URANS, k-omega SST) on
the whole domain, started from the steady solution on the same mesh, and
the reduction of the cone's force history to its mean, its rms fluctuation
and its dominant frequency."""
import math
import os

from foam import header

PIMPLE_SCHEMES_DDT = "ddtSchemes      { default steadyState; }"
# the largest Courant number the time step adapts to: PIMPLE's outer
# correctors keep it stable above 1, and 4 puts about 15 steps in a period
# of the jet's shear-layer frequency (St 0.45 on D at 130 Pa, 2.3 kHz)
MAX_CO = 4.0


def control_dict(end_time, dt, max_co, funcs):
    return header("dictionary", "controlDict") + f"""
application     pimpleFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {end_time:.9g};
deltaT          {dt:.9g};
adjustTimeStep  yes;
maxCo           {max_co:g};
maxDeltaT       1;
writeControl    adjustableRunTime;
writeInterval   {end_time:.9g};
purgeWrite      1;
writeFormat     ascii;
writePrecision  10;
writeCompression off;
timeFormat      general;
timePrecision   10;
runTimeModifiable false;

functions
{{
{funcs}
}}
"""


def schemes(steady_text):
    if steady_text.count(PIMPLE_SCHEMES_DDT) != 1:
        raise ValueError("fvSchemes: no steady ddt line to replace")
    return steady_text.replace(PIMPLE_SCHEMES_DDT, "ddtSchemes      { default backward; }")


def solution(steady_text):
    """fvSolution for PIMPLE: the steady one's solvers, their Final copies,
    two outer correctors (under-relaxed but the last) and two pressure
    correctors per outer one."""
    solvers = steady_text[steady_text.index("solvers"):steady_text.index("potentialFlow")]
    solvers = solvers.rstrip().rstrip("}")
    solvers += """    "(p|Phi)Final"
    {
        solver          GAMG;
        smoother        GaussSeidel;
        tolerance       1e-7;
        relTol          0;
    }
    "(U|k|omega)Final"
    {
        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       1e-8;
        relTol          0;
    }
}
"""
    return header("dictionary", "fvSolution") + "\n" + solvers + """
PIMPLE
{
    nOuterCorrectors 2;
    nCorrectors     2;
    nNonOrthogonalCorrectors 1;
}
relaxationFactors
{
    fields          { p 0.3; pFinal 1; }
    equations       { "(U|k|omega)" 0.7; "(U|k|omega)Final" 1; }
}
"""


def start_from_steady(case):
    """The steady solver's last time becomes the transient case's 0/."""
    import shutil
    times = [t for t in os.listdir(case) if t.replace(".", "", 1).isdigit() and t != "0"]
    last = max(times, key=float)
    shutil.rmtree(os.path.join(case, "0"))
    os.replace(os.path.join(case, last), os.path.join(case, "0"))
    for t in times:
        if t != last:
            shutil.rmtree(os.path.join(case, t), ignore_errors=True)
    shutil.rmtree(os.path.join(case, "postProcessing"), ignore_errors=True)
    uni = os.path.join(case, "0", "uniform")
    shutil.rmtree(uni, ignore_errors=True)


def history(path, scale):
    """(t, Fx, Fy, Fz) rows of a forces function's force.dat."""
    rows = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        v = [float(x) for x in line.replace("(", " ").replace(")", " ").split()]
        rows.append((v[0], scale * v[1], scale * v[2], scale * v[3]))
    return rows


def spectrum_peak(ts, xs, fmin, fmax, n=2048):
    """The frequency of the largest amplitude of x(t) between fmin and fmax:
    x resampled on n uniform times, its mean removed, a Hann window, and
    the discrete Fourier transform at each bin (direct sums: n is small)."""
    t0, t1 = ts[0], ts[-1]
    dt = (t1 - t0) / (n - 1)
    u, j = [], 0
    for i in range(n):
        t = t0 + i * dt
        while j + 1 < len(ts) - 1 and ts[j + 1] < t:
            j += 1
        f = (t - ts[j]) / (ts[j + 1] - ts[j]) if ts[j + 1] > ts[j] else 0.0
        u.append(xs[j] + f * (xs[j + 1] - xs[j]))
    m = sum(u) / n
    w = [(u[i] - m) * 0.5 * (1 - math.cos(2 * math.pi * i / (n - 1))) for i in range(n)]
    best = (0.0, 0.0)
    for k in range(1, n // 2):
        f = k / (n * dt)
        if f < fmin or f > fmax:
            continue
        re = sum(w[i] * math.cos(2 * math.pi * k * i / n) for i in range(n))
        im = sum(w[i] * math.sin(2 * math.pi * k * i / n) for i in range(n))
        a = math.hypot(re, im)
        if a > best[1]:
            best = (f, a)
    return best[0], 1.0 / (n * dt)


def reduce(case, area, dp, scale, settle):
    """The force over the times after `settle` seconds: mean, rms about the
    mean, the dominant frequency of Fx and Fy, over A dP."""
    from run import func_file
    rows = [r for r in history(func_file(case, "coneForce", "force.dat"), scale) if r[0] >= settle]
    n = len(rows)
    res = {"samples": n, "t_span_s": rows[-1][0] - rows[0][0]}
    ts = [r[0] for r in rows]
    for i, a in ((1, "x"), (2, "y"), (3, "z")):
        xs = [r[i] for r in rows]
        # the time average (steps are not equal)
        mean = sum(0.5 * (xs[k] + xs[k + 1]) * (ts[k + 1] - ts[k]) for k in range(n - 1)) / (ts[-1] - ts[0])
        var = sum(0.5 * ((xs[k] - mean) ** 2 + (xs[k + 1] - mean) ** 2) * (ts[k + 1] - ts[k])
                  for k in range(n - 1)) / (ts[-1] - ts[0])
        res[f"F{a}_mean_over_AdP"] = mean / (area * dp)
        res[f"F{a}_rms_over_AdP"] = math.sqrt(var) / (area * dp)
        if a != "z":
            f, df = spectrum_peak(ts, xs, 2.0 / (ts[-1] - ts[0]), 1e5)
            res[f"F{a}_peak_hz"] = f
            res["df_hz"] = df
    return res
