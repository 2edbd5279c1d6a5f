/* src/sim/model.c: forces, potential and energy of the pendulum over a design
 * (the paper's "Physical Model", with the rigid rod-and-tip pendulum and the
 * jet force from the jet's momentum flux derived in docs/physics.md). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "sim/model_internal.h"
#include "plenum/common.h"
#include "plenum/drill.h"
#include "util/names_internal.h"

static const char *const kind_names[] = {[PLENUM_MODEL_PHYSICAL] = "physical",
                                         [PLENUM_MODEL_PAPER] = "paper",
                                         [PLENUM_MODEL_DRIVEN] = "driven"};

const char *plenum_model_kind_to_string(plenum_model_kind k)
{
	return PLENUM_NAME_OF_(kind_names, k, "unknown");
}

int plenum_model_kind_from_string(plenum_model_kind *out, const char *s)
{
	int i = PLENUM_NAME_INDEX_(kind_names, s, PLENUM_NAME_EXACT);
	if (i < 0)
		return plenum_error(PLENUM_EINPUT, "unknown model '%s' (expected physical, paper or driven)",
		                    s ? s : "");
	*out = (plenum_model_kind)i;
	return 0;
}

const char *plenum_model_kind_integrator(plenum_model_kind k)
{
	return k == PLENUM_MODEL_PAPER ? "paper" : "verlet";
}

double plenum_model_kind_dt(plenum_model_kind k)
{
	return k == PLENUM_MODEL_PAPER ? 0.05 : 1e-3;
}

double plenum_pendulum_stiffness(const plenum_pendulum *p, double gravity)
{
	/* Gravity's torque about the pivot, (m_rod L / 2 + m_tip L) g theta,
	 * with the tip at L theta. */
	return (0.5 * p->rod_mass + (p->mass - p->rod_mass)) * gravity / p->length;
}

double plenum_pendulum_effective_mass(const plenum_pendulum *p)
{
	/* I / L^2 with I = m_rod L^2 / 3 + m_tip L^2. */
	return p->rod_mass / 3.0 + (p->mass - p->rod_mass);
}

double plenum_jet_coefficient(const plenum_design *d)
{
	const plenum_calibration *c = &d->calibration;
	if (c->present) {
		return d->air.jet_factor * plenum_calibration_coefficient(d, c);
	}
	/* The CFD study's, as calibrate measures C (docs/cfd.md), for a #32
	 * hole; the jet's momentum flux, and so its push, goes as Cd. */
	return d->air.jet_factor * PLENUM_JET_C_CFD * d->air.discharge / PLENUM_JET_CD_CFD;
}

/* The widths of the fades of a hole's jet (docs/driven.md): its velocity
 * half-width b = r0 + S z at the apex's height and at the rim's, the apex
 * fading in over 1.2 b and the rim out over 1.2 b either side of it. */
static void jet_widths(const plenum_pendulum *p, double dia, double *w_apex, double *w_rim)
{
	double r0 = 0.5 * dia;
	double b_apex = r0 + PLENUM_JET_SPREAD * PLENUM_CONE_GAP;
	double b_rim = r0 + PLENUM_JET_SPREAD * (PLENUM_CONE_GAP + p->cone_radius / tan(p->cone_half_angle));
	*w_apex = 1.2 * b_apex;
	*w_rim = 1.2 * b_rim;
}

double plenum_jet_share(const plenum_design *d, double dp, double rho)
{
	return plenum_jet_profile(dp, rho / d->pendulum.cone_radius);
}

double plenum_jet_reach(const plenum_design *d, double dia)
{
	(void)dia;
	return d->pendulum.cone_radius * (PLENUM_PROFILE_CELLS / PLENUM_PROFILE_PER_RC);
}

double plenum_design_open_area(const plenum_design *d)
{
	double area = 0.0;
	for (size_t i = 0; i < d->nholes; i++) {
		double dia = plenum_hole_diameter(&d->holes[i]);
		area += M_PI * dia * dia / 4.0;
	}
	return area;
}

double plenum_design_max_pressure(const plenum_design *d)
{
	const plenum_calibration *c = &d->calibration;
	if (c->open && d->air.supply == PLENUM_SUPPLY_FLOW) {
		/* The orifice equation through the holes in parallel,
		 * dP = rho / 2 (Q / (Cd A))^2: the reading pins Q / Cd, so other
		 * holes of area A hold the reading times (A_read / A)^2. */
		double area = plenum_design_open_area(d);
		if (!(area > 0.0))
			return 0.0;
		double f = c->open_area / area;
		return 0.5 * (c->open_lo + c->open_hi) * f * f;
	}
	return plenum_design_plenum_pressure(d) - d->air.ambient_pressure;
}

double plenum_design_quality(const plenum_design *d)
{
	const plenum_calibration *c = &d->calibration;
	if (!c->present || !(c->halving > 0.0))
		return 0.0;
	double q = M_PI * c->halving / M_LN2;
	return sqrt(q * q + 0.25);
}

double plenum_calibration_coefficient(const plenum_design *d, const plenum_calibration *c)
{
	/* The tip settles where the spring balances the share of the jet that
	 * reaches it: k d = C A P phi(d), A the hole's area times its
	 * discharge relative to #32's (the push goes as the momentum flux). */
	double dia = plenum_drill_diameter(c->drill);
	double area = M_PI * dia * dia / 4.0 * plenum_jet_discharge_ratio(dia);
	double share = plenum_jet_share(d, c->pressure, c->deflection);
	return plenum_pendulum_stiffness(&d->pendulum, d->air.gravity) * c->deflection /
	       (area * c->pressure * share);
}

/* The open-valve reading of from, into to. */
static void take_open(plenum_calibration *to, const plenum_calibration *from)
{
	to->open = from->open;
	to->open_lo = from->open_lo;
	to->open_hi = from->open_hi;
	to->open_area = from->open_area;
	memcpy(to->open_unit, from->open_unit, sizeof to->open_unit);
}

int plenum_design_calibrate(plenum_design *d, const plenum_calibration *c)
{
	if (c->open) {
		if (!isfinite(c->open_lo) || !(c->open_lo > 0.0) || !(c->open_hi >= c->open_lo) ||
		    c->open_hi > 1e7)
			return plenum_error(PLENUM_EINPUT, "the open-valve pressure must be above ambient, "
			                                   "below 10 MPa, its high at least its low (it is "
			                                   "%g-%g Pa)", c->open_lo, c->open_hi);
		if (!isfinite(c->open_area) || !(c->open_area > 0.0))
			return plenum_error(PLENUM_EINPUT, "the open-valve pressure needs the holes' area "
			                                   "it was read through (it is %g mm2)",
			                                   c->open_area * 1e6);
	}
	/* The static deflection is recorded when any of its readings is given. */
	int jet = c->present || c->drill != 0 || c->pressure != 0.0 || c->deflection != 0.0;
	if (!jet) {
		/* The open-valve pressure alone: the jet keeps what it had. */
		if (!(isfinite(c->halving) && c->halving >= 0.0))
			return plenum_error(PLENUM_EINPUT, "the ring-down must halve in a positive number of "
			                                   "swings (got %g)", c->halving);
		plenum_calibration m = d->calibration;
		if (c->open)
			take_open(&m, c);
		if (c->halving > 0.0)
			m.halving = c->halving;
		d->calibration = m;
		return 0;
	}
	double dia = plenum_drill_diameter(c->drill);
	if (!(dia > 0.0))
		return plenum_error(PLENUM_EINPUT, "drill code %d is not a number or metric drill", c->drill);
	if (!isfinite(c->pressure) || !(c->pressure > 0.0) || c->pressure > 1e7)
		return plenum_error(PLENUM_EINPUT, "the manometer's pressure must be above ambient and "
		                                   "below 10 MPa (it is %g Pa)", c->pressure);
	if (!isfinite(c->halving) || c->halving < 0.0 || c->halving > 1e6)
		return plenum_error(PLENUM_EINPUT, "the ring-down must halve in a positive number of "
		                                   "swings (got %g)", c->halving);
	if (c->halving > 0.0 && c->halving < 0.5)
		return plenum_error(PLENUM_EINPUT, "an amplitude that halves in %g swings is "
		                                   "overdamped, not a ring-down", c->halving);
	if (!isfinite(c->deflection) || !(c->deflection > 0.0))
		return plenum_error(PLENUM_EINPUT, "the deflection must be positive (it is %g mm)",
		                    c->deflection * 1e3);
	double reach = plenum_jet_reach(d, dia);
	if (!(c->deflection < reach))
		return plenum_error(PLENUM_EINPUT, "a deflection of %.2f mm cannot come from the jet: "
		                    "a %.2f mm hole's jet reaches the cone only within %.1f mm of it "
		                    "(1.3 cone radii, the computed push's last offset), so the tip settles closer "
		                    "than that or swings off the hole; check that the open hole sits "
		                    "under the rest point",
		                    c->deflection * 1e3, dia * 1e3, reach * 1e3);
	double cj = plenum_calibration_coefficient(d, c);
	if (!(cj >= PLENUM_CALIBRATION_C_MIN && cj <= PLENUM_CALIBRATION_C_MAX))
		return plenum_error(PLENUM_EINPUT, "a deflection of %.2f mm at %.1f Pa over a %.2f mm "
		                    "hole needs a jet coefficient of %.3g, outside the %g-%g any jet "
		                    "could give (the CFD study computes %.3f); check the "
		                    "units of the pressure and the deflection, and the pendulum's mass",
		                    c->deflection * 1e3, c->pressure, dia * 1e3, cj,
		                    PLENUM_CALIBRATION_C_MIN, PLENUM_CALIBRATION_C_MAX, PLENUM_JET_C_CFD);
	/* A new deflection keeps an open-valve pressure read before. */
	plenum_calibration m = *c;
	m.present = 1;
	if (!c->open)
		take_open(&m, &d->calibration);
	d->calibration = m;
	return 0;
}

char *plenum_calibration_describe(char *buf, size_t n, const plenum_design *d, int part)
{
	const plenum_calibration *c = &d->calibration;
	double cj = plenum_jet_coefficient(d), q = plenum_design_quality(d);
	size_t k = 0;
#define PUT(...) (k += (size_t)snprintf(buf + (k < n ? k : n), k < n ? n - k : 0, __VA_ARGS__))
	if (n)
		buf[0] = 0;
	if (part == 3) {
		/* One short line, for the template's key. */
		char dn[PLENUM_DRILL_NAME_MAX];
		if (c->present)
			PUT("C %.3f (%s, %.2f mm at %.1f mmH2O)", cj, plenum_drill_name(dn, sizeof dn, c->drill),
			    c->deflection * 1e3, c->pressure / 9.80665);
		else
			PUT("C %.3f derived", cj);
		if (q > 0)
			PUT(", Q %.0f", q);
		if (c->open)
			PUT(", valve open %.1f mmH2O measured", c->open_lo / 9.80665);
		else if (d->air.supply == PLENUM_SUPPLY_FLOW)
			PUT(", %.2f cfm stated", d->air.flow / (0.028316846592 / 60));
		if (!c->present && !c->open)
			PUT("; not measured");
		return buf;
	}
	if (part != 2) {
		if (c->present) {
			char dn[PLENUM_DRILL_NAME_MAX];
			PUT("%s at %.1f mmH2O (%.1f Pa) deflects the tip %.2f mm: C %.3f",
			    plenum_drill_name(dn, sizeof dn, c->drill), c->pressure / 9.80665, c->pressure,
			    c->deflection * 1e3, cj);
		} else {
			PUT("C %.3f derived (Cd %.2f), not measured", cj, d->air.discharge);
		}
		if (q > 0)
			PUT("; halves in %g swings: Q %.1f", c->halving, q);
	}
	if (part != 1) {
		if (k)
			PUT("; ");
		if (c->open) {
			PUT("valve open %.1f", c->open_lo / 9.80665);
			if (c->open_hi != c->open_lo)
				PUT("-%.1f", c->open_hi / 9.80665);
			PUT(" mmH2O through %.1f mm2 of holes", c->open_area * 1e6);
		} else if (d->air.supply == PLENUM_SUPPLY_FLOW) {
			PUT("supply %.2f cfm as stated, not measured", d->air.flow / (0.028316846592 / 60));
		} else {
			PUT("regulated at %.1f mmH2O", plenum_design_max_pressure(d) / 9.80665);
		}
	}
#undef PUT
	return buf;
}

double plenum_design_kappa(const plenum_design *d, double dp)
{
	if (d->nholes == 0)
		return 0.0;
	double area = 0.0;
	for (size_t i = 0; i < d->nholes; i++) {
		double dia = plenum_hole_diameter(&d->holes[i]);
		area += M_PI * dia * dia / 4.0;
	}
	area /= (double)d->nholes;
	double k = plenum_pendulum_stiffness(&d->pendulum, d->air.gravity);
	return plenum_jet_coefficient(d) * area * dp / (k * d->pendulum.cone_radius);
}

static uint64_t splitmix64(uint64_t *x)
{
	uint64_t z = (*x += 0x9e3779b97f4a7c15ull);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
	return z ^ (z >> 31);
}

typedef struct {
	double x, y, d;
	int id, drill;
} hole_key;

static int cmp_hole(const void *a, const void *b)
{
	const hole_key *p = a, *q = b;
	if (p->x != q->x)
		return p->x < q->x ? -1 : 1;
	if (p->y != q->y)
		return p->y < q->y ? -1 : 1;
	if (p->d != q->d)
		return p->d < q->d ? -1 : 1;
	return (p->id > q->id) - (p->id < q->id);
}

static int positive_finite(double v)
{
	return isfinite(v) && v > 0.0;
}

/* Distance from (px, py) to the rectangle [x0, x1] x [y0, y1]. */
static double rect_distance(double px, double py, double x0, double y0, double x1, double y1)
{
	double dx = px < x0 ? x0 - px : (px > x1 ? px - x1 : 0.0);
	double dy = py < y0 ? y0 - py : (py > y1 ? py - y1 : 0.0);
	return sqrt(dx * dx + dy * dy);
}

/* The candidate grid: cells of a sixteenth of the cone radius, so a list
 * holds the acting holes and a thin fringe.  A cell lists every hole whose
 * cone comes within half a cell of it, so that its list also serves any
 * point less than half a cell away (PLENUM_GRID_NEAR): the batched lanes
 * look up a step's candidates at its start, before its end is known. */
static int build_grid(plenum_model *m)
{
	m->gnx = m->gny = 0;
	m->gx0 = m->gy0 = 0.0;
	m->ginv = 1.0;
	if (m->n == 0) {
		/* No cells; cell 0's empty bounds and a record for the lanes to
		 * point at. */
		m->cstart = calloc(2, sizeof *m->cstart);
		m->crec = aligned_alloc(32, sizeof *m->crec);
		if (!m->cstart || !m->crec)
			return plenum_error(PLENUM_ENOMEM, "out of memory");
		memcpy(m->crec[0], m->rec[0], sizeof m->crec[0]);
		return 0;
	}
	double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
	for (size_t j = 0; j < m->n; j++) {
		x0 = fmin(x0, m->hx[j]);
		x1 = fmax(x1, m->hx[j]);
		y0 = fmin(y0, m->hy[j]);
		y1 = fmax(y1, m->hy[j]);
	}
	/* A sixteenth of the cone radius keeps a cell's list close to the holes
	 * that act in it; a design of very many holes gets coarser cells, so
	 * that the lists (each hole is filed in about pi (rc / cell + 1)^2
	 * cells, with a 32-byte record per entry) stay within 2e6 entries. */
	double cell = m->rc / 16.0, sup = sqrt(m->sup2);
	while ((double)m->n * M_PI * (sup / cell + 1.5) * (sup / cell + 1.5) > 2e6 &&
	       cell < 4.0 * m->rc)
		cell *= 2.0;
	/* A margin of two cells beyond the cones: the grid's outermost rows and
	 * columns list no hole, so a point clamped onto them (as the batched
	 * lanes clamp a point off the grid) finds no candidates, as it should.
	 * Hole sets spread far beyond a cone radius get a coarser grid rather
	 * than an enormous one. */
	double pad, nx, ny;
	for (;;) {
		pad = sqrt(m->sup2) + 2.0 * cell;
		nx = ceil((x1 - x0 + 2.0 * pad) / cell);
		ny = ceil((y1 - y0 + 2.0 * pad) / cell);
		if (nx * ny <= 4e6)
			break;
		cell *= 2.0;
	}
	x0 -= pad;
	y0 -= pad;
	m->gx0 = x0;
	m->gy0 = y0;
	m->ginv = 1.0 / cell;
	m->gnear2 = (PLENUM_GRID_NEAR * cell) * (PLENUM_GRID_NEAR * cell);
	m->gnx = (int)nx;
	m->gny = (int)ny;
	size_t ncell = (size_t)m->gnx * (size_t)m->gny;
	m->cstart = calloc(ncell + 1, sizeof *m->cstart);
	if (!m->cstart)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	/* A cell's true extent, widened by a hair so that rounding in the cell
	 * index can never put a point outside the cell it is filed under. */
	double eps = cell * 1e-6;
	double reach = sqrt(m->sup2) + PLENUM_GRID_NEAR * cell + eps;
	int span = (int)ceil(reach / cell) + 1;
	/* Two passes: count, then fill, walking each hole's neighbourhood. */
	for (int pass = 0; pass < 2; pass++) {
		if (pass == 1) {
			size_t total = 0;
			for (size_t c = 0; c < ncell; c++) {
				size_t k = m->cstart[c];
				m->cstart[c] = (uint32_t)total;
				total += k;
			}
			m->cstart[ncell] = (uint32_t)total;
			if (total > UINT32_MAX / 2)
				return plenum_error(PLENUM_EINPUT, "too many holes for the simulator's grid");
			m->clist = malloc((total ? total : 1) * sizeof *m->clist);
			if (!m->clist)
				return plenum_error(PLENUM_ENOMEM, "out of memory");
		}
		uint32_t *fill = NULL;
		if (pass == 1) {
			fill = calloc(ncell ? ncell : 1, sizeof *fill);
			if (!fill)
				return plenum_error(PLENUM_ENOMEM, "out of memory");
		}
		for (size_t j = 0; j < m->n; j++) {
			int cx = (int)((m->hx[j] - x0) / cell), cy = (int)((m->hy[j] - y0) / cell);
			for (int iy = cy - span; iy <= cy + span; iy++) {
				if (iy < 0 || iy >= m->gny)
					continue;
				for (int ix = cx - span; ix <= cx + span; ix++) {
					if (ix < 0 || ix >= m->gnx)
						continue;
					double rx0 = x0 + ix * cell - eps, ry0 = y0 + iy * cell - eps;
					if (rect_distance(m->hx[j], m->hy[j], rx0, ry0, rx0 + cell + 2 * eps,
					                  ry0 + cell + 2 * eps) > reach)
						continue;
					size_t c = (size_t)iy * (size_t)m->gnx + (size_t)ix;
					if (pass == 0)
						m->cstart[c]++;
					else
						m->clist[m->cstart[c] + fill[c]++] = (uint32_t)j;
				}
			}
		}
		free(fill);
	}
	/* Behind the records, as many far sentinels as the longest list, so
	 * that lanes reading past their own list stay in the array. */
	size_t total = m->cstart[ncell], longest = 0;
	for (size_t c = 0; c < ncell; c++)
		longest = m->cstart[c + 1] - m->cstart[c] > longest ? m->cstart[c + 1] - m->cstart[c]
		                                                    : longest;
	m->crec = aligned_alloc(32, (total + longest + 1) * sizeof *m->crec);
	if (!m->crec)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	for (size_t k = 0; k < total; k++)
		memcpy(m->crec[k], m->rec[m->clist[k]], sizeof m->crec[k]);
	for (size_t k = total; k <= total + longest; k++)
		memcpy(m->crec[k], m->rec[m->n], sizeof m->crec[k]);
	return 0;
}

int plenum_model_new(plenum_model **out, const plenum_design *d, const plenum_model_options *opts)
{
	plenum_model_options o = PLENUM_MODEL_OPTIONS_INIT;
	plenum_model *m = NULL;
	hole_key *keys = NULL;
	plenum_hole *sorted = NULL;
	int rc = 0;
	if (opts)
		o = *opts;
	*out = NULL;
	const plenum_pendulum *p = &d->pendulum;
	const plenum_air *air = &d->air;
	if (!positive_finite(p->length) || !positive_finite(p->mass) ||
	    !positive_finite(p->cone_radius) || !positive_finite(air->gravity) ||
	    !isfinite(p->cone_half_angle) || p->cone_half_angle <= 0.0 ||
	    p->cone_half_angle >= M_PI / 2) {
		rc = plenum_error(PLENUM_EINPUT, "the pendulum's length, mass, cone radius, cone half-angle "
		                                 "and gravity must be positive and finite (half-angle below 90deg)");
		goto done;
	}
	if (!isfinite(p->rod_mass) || p->rod_mass < 0.0 || p->rod_mass > p->mass) {
		rc = plenum_error(PLENUM_EINPUT, "the rod's mass must lie between 0 and the pendulum's mass");
		goto done;
	}
	if (!(o.pressure < 0.0) && !(isfinite(o.pressure) && o.pressure <= 1e7)) {
		rc = plenum_error(PLENUM_EINPUT, "plenum pressure setting must be finite and at most 10 MPa "
		                                 "above ambient");
		goto done;
	}
	if (!isfinite(o.damping_q) || o.damping_q < 0.0) {
		rc = plenum_error(PLENUM_EINPUT, "damping quality factor must be positive (0 for none)");
		goto done;
	}
	if (o.kind != PLENUM_MODEL_PHYSICAL && o.kind != PLENUM_MODEL_PAPER &&
	    o.kind != PLENUM_MODEL_DRIVEN) {
		rc = plenum_error(PLENUM_EINPUT, "unknown model kind");
		goto done;
	}
	m = calloc(1, sizeof *m);
	if (!m) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	m->kind = o.kind;
	/* The paper's program swings a point mass; the physical model the rigid
	 * rod with its tip. */
	if (o.kind == PLENUM_MODEL_PAPER) {
		m->mass = p->mass;
		m->w2 = air->gravity / p->length;
	} else {
		m->mass = plenum_pendulum_effective_mass(p);
		m->w2 = plenum_pendulum_stiffness(p, air->gravity) / m->mass;
	}
	m->gamma = o.damping_q > 0.0 ? sqrt(m->w2) / o.damping_q : 0.0;
	m->rc = p->cone_radius;
	m->rc2 = p->cone_radius * p->cone_radius;
	m->sup2 = m->rc2;

	m->n = d->nholes;
	size_t n = m->n + 1; /* and a sentinel that never acts, for padded lanes */
	keys = malloc(n * sizeof *keys);
	m->hx = malloc(n * sizeof *m->hx);
	m->hy = malloc(n * sizeof *m->hy);
	m->ha = malloc(n * sizeof *m->ha);
	m->hf = malloc(n * sizeof *m->hf);
	m->hd = malloc(n * sizeof *m->hd);
	m->id = malloc(n * sizeof *m->id);
	m->key = malloc(n * sizeof *m->key);
	if (!keys || !m->hx || !m->hy || !m->ha || !m->hf || !m->hd || !m->id || !m->key) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	for (size_t j = 0; j < m->n; j++) {
		const plenum_hole *h = &d->holes[j];
		double dia = plenum_hole_diameter(h);
		if (!isfinite(h->x) || !isfinite(h->y) || !(dia > 0.0)) {
			rc = plenum_error(PLENUM_EINPUT, "hole %d: position must be finite and drill #%d known",
			                  h->id, h->drill);
			goto done;
		}
		keys[j] = (hole_key){h->x, h->y, dia, h->id, h->drill};
	}
	qsort(keys, m->n, sizeof *keys, cmp_hole);
	/* The plenum pressure from the holes in canonical order, so that a flow
	 * supply's sum of areas does not depend on the design's order. */
	sorted = malloc(n * sizeof *sorted);
	if (!sorted) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	for (size_t j = 0; j < m->n; j++)
		sorted[j] = (plenum_hole){keys[j].id, keys[j].x, keys[j].y, keys[j].drill};
	plenum_design canon = *d;
	canon.holes = sorted;
	/* A measured open-valve pressure is the valve's limit (max_pressure). */
	int measured = d->calibration.open && air->supply == PLENUM_SUPPLY_FLOW;
	double pressure = o.pressure >= 0.0 ? air->ambient_pressure + o.pressure
	                  : measured        ? air->ambient_pressure + plenum_design_max_pressure(&canon)
	                                    : plenum_design_plenum_pressure(&canon);
	double dp = pressure - air->ambient_pressure;
	if (!isfinite(dp) || dp < 0.0) {
		rc = plenum_error(PLENUM_EINPUT, "the plenum pressure (%.6g Pa) must be finite and at least "
		                                 "the ambient pressure (%.6g Pa)", pressure, air->ambient_pressure);
		goto done;
	}
	m->pressure = pressure;
	double sign = o.kind == PLENUM_MODEL_PAPER ? -1.0 : 1.0;
	double cj = o.kind == PLENUM_MODEL_PAPER ? 2.0 * sin(p->cone_half_angle)
	                                         : plenum_jet_coefficient(d);
	if (!isfinite(cj) || cj < 0.0) {
		rc = plenum_error(PLENUM_EINPUT, "the jet coefficient (%g) must be finite and positive", cj);
		goto done;
	}
	uint64_t seq = 0x243f6a8885a308d3ull;
	m->wells = 0.0;
	for (size_t j = 0; j < m->n; j++) {
		double area = M_PI * keys[j].d * keys[j].d / 4.0;
		double f = cj * area * dp * (o.kind == PLENUM_MODEL_PAPER ? 1.0 : plenum_jet_discharge_ratio(keys[j].d));
		m->hx[j] = keys[j].x;
		m->hy[j] = keys[j].y;
		m->hd[j] = keys[j].d;
		m->id[j] = keys[j].id;
		m->hf[j] = f;
		m->ha[j] = sign * f / m->mass;
		m->key[j] = splitmix64(&seq) | 1u;
		m->wells += f * m->rc;
	}
	m->hx[m->n] = m->hy[m->n] = 1e100;
	m->ha[m->n] = m->hf[m->n] = m->hd[m->n] = 0.0;
	m->id[m->n] = 0;
	m->key[m->n] = 0;
	if (o.kind != PLENUM_MODEL_PAPER) {
		/* A round jet leaves with about the hole's radius as its velocity
		 * half-width b and spreads by PLENUM_JET_SPREAD per unit of height;
		 * its momentum flux across it is close to a Gaussian of standard
		 * deviation 0.6 b, whose share on either side of an edge a smoothstep
		 * over two standard deviations either side follows within 2.3 %
		 * (docs/driven.md). */
		double a = p->cone_half_angle;
		m->apex_inv = malloc(n * sizeof *m->apex_inv);
		m->rim0 = malloc(n * sizeof *m->rim0);
		m->rim_inv = malloc(n * sizeof *m->rim_inv);
		m->hsup2 = malloc(n * sizeof *m->hsup2);
		m->entrain = malloc(n * sizeof *m->entrain);
		m->prof = aligned_alloc(32, sizeof(double[PLENUM_PROFILE_CELLS][4]));
		m->ptail = malloc((PLENUM_PROFILE_CELLS + 1) * sizeof *m->ptail);
		if (!m->apex_inv || !m->rim0 || !m->rim_inv || !m->hsup2 || !m->entrain || !m->prof ||
		    !m->ptail) {
			rc = plenum_error(PLENUM_ENOMEM, "out of memory");
			goto done;
		}
		plenum_profile_build_(dp, PLENUM_JET_C_CFD, m->prof, m->ptail);
		m->pinv = PLENUM_PROFILE_PER_RC / m->rc;
		double reach = m->rc * (PLENUM_PROFILE_CELLS / PLENUM_PROFILE_PER_RC);
		double widest = 0.0;
		for (size_t j = 0; j <= m->n; j++) {
			double w_apex, w_rim;
			jet_widths(p, m->hd[j], &w_apex, &w_rim);
			/* The apex's fade must end before the rim's begins, so that
			 * the share is one or the other (and the hill has its closed
			 * form, plenum_model_potential). */
			if (j < m->n && !(m->rc - w_rim >= w_apex)) {
				rc = plenum_error(PLENUM_EINPUT,
				                  "a cone of radius %.1f mm is too small for the jet of a "
				                  "%.2f mm hole: its fade at the rim (%.1f mm) would reach "
				                  "the fade at its apex (%.1f mm); use a cone of at least "
				                  "%.1f mm",
				                  m->rc * 1e3, m->hd[j] * 1e3, w_rim * 1e3, w_apex * 1e3,
				                  (w_apex + w_rim) * 1e3);
				goto done;
			}
			m->apex_inv[j] = 1.0 / w_apex;
			m->rim0[j] = m->rc - w_rim;
			m->rim_inv[j] = 1.0 / (2.0 * w_rim);
			m->hsup2[j] = reach * reach * (1.0 + 1e-9);
			/* A round jet's mass flux grows by entrainment as 0.32 z / d_e
			 * times the hole's (Ricou and Spalding 1961), d_e the jet's
			 * own diameter at the vena contracta, d sqrt(Cd / Cv); nearer
			 * the hole it is the hole's own. */
			double de = m->hd[j] * sqrt(d->air.discharge / PLENUM_JET_CV);
			m->entrain[j] = de > 0.0 ? PLENUM_JET_ENTRAIN / de : 0.0;
			if (j < m->n)
				widest = fmax(widest, w_rim);
		}
		m->sup2 = fmax(reach, m->rc + widest) * fmax(reach, m->rc + widest);
		m->half_angle = a;
		m->inv_len = 1.0 / p->length;
		m->inv_sin2a = 1.0 / sin(2.0 * a);
		/* The jets' drag: the push is M sin(a) cos(a) and the drag rate
		 * mdot cos^2(a) / m_eff with mdot = M / U, so it is the push's
		 * acceleration times cot(a) / U, U the jet's speed at the hole. */
		double u0 = PLENUM_JET_CV * sqrt(2.0 * dp / air->density);
		m->cot_a = 1.0 / tan(a);
		m->drag_coef = u0 > 0.0 ? m->cot_a / u0 : 0.0;
	}
	m->rec = aligned_alloc(32, ((n * sizeof *m->rec + 31) / 32) * 32);
	if (!m->rec) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	for (size_t j = 0; j <= m->n; j++) {
		m->rec[j][0] = m->hx[j];
		m->rec[j][1] = m->hy[j];
		m->rec[j][2] = m->kind == PLENUM_MODEL_PHYSICAL ? m->ha[j] * m->pinv : m->ha[j];
		m->rec[j][3] = 0.0;
	}
	rc = build_grid(m);
done:
	free(keys);
	free(sorted);
	if (rc < 0) {
		plenum_model_free(m);
		return rc;
	}
	*out = m;
	return 0;
}

void plenum_model_free(plenum_model *m)
{
	if (!m)
		return;
	free(m->hx);
	free(m->hy);
	free(m->ha);
	free(m->hf);
	free(m->hd);
	free(m->id);
	free(m->key);
	free(m->rec);
	free(m->cstart);
	free(m->clist);
	free(m->crec);
	free(m->apex_inv);
	free(m->rim0);
	free(m->rim_inv);
	free(m->hsup2);
	free(m->entrain);
	free(m->prof);
	free(m->ptail);
	free(m);
}

plenum_model_kind plenum_model_get_kind(const plenum_model *m) { return m->kind; }
size_t plenum_model_nholes(const plenum_model *m) { return m->n; }
double plenum_model_cone_radius(const plenum_model *m) { return m->rc; }
double plenum_model_mass(const plenum_model *m) { return m->mass; }
double plenum_model_stiffness(const plenum_model *m) { return m->mass * m->w2; }
double plenum_model_omega(const plenum_model *m) { return sqrt(m->w2); }
double plenum_model_period(const plenum_model *m) { return 2.0 * M_PI / sqrt(m->w2); }
double plenum_model_plenum_pressure(const plenum_model *m) { return m->pressure; }
double plenum_model_damping_rate(const plenum_model *m) { return m->gamma; }

plenum_model_hole plenum_model_get_hole(const plenum_model *m, size_t i)
{
	plenum_model_hole h = {m->id[i], m->hx[i], m->hy[i], m->hd[i], m->hf[i]};
	return h;
}

void plenum_model_accel(const plenum_model *m, double x, double y, double vx, double vy,
                        double *ax, double *ay)
{
	uint64_t sig;
	double md2, g[3] = {0.0, 0.0, 0.0};
	plenum_model_accel_point_(m, x, y, ax, ay, &sig, &md2, g);
	*ax -= m->gamma * vx + (g[0] * vx + g[1] * vy);
	*ay -= m->gamma * vy + (g[1] * vx + g[2] * vy);
}

void plenum_model_power(const plenum_model *m, double x, double y, double vx, double vy,
                        double *jets, double *damping)
{
	/* The jets' sum as the integrators form it: the same holes of the
	 * cell's list in the same order (plenum_model_accel_grid and
	 * plenum_model_accel_driven_). */
	double sx = 0.0, sy = 0.0, g[3] = {0.0, 0.0, 0.0};
	uint32_t cnt;
	const uint32_t *list = plenum_model_cell(m, x, y, &cnt);
	for (uint32_t i = 0; i < cnt; i++) {
		double fx, fy;
		if (m->kind == PLENUM_MODEL_DRIVEN)
			plenum_model_jet_driven_(m, list[i], x, y, &sx, &sy, g);
		else if (plenum_model_jet(m, list[i], x, y, &fx, &fy)) {
			sx += fx;
			sy += fy;
		}
	}
	/* + 0.0: a jet of no force makes -0 against a negative velocity. */
	*jets = m->mass * (sx * vx + sy * vy) + 0.0;
	/* The damping's loss: the linear damping's, and the driven model's
	 * jets' drag, v . g v. */
	*damping = m->mass * m->gamma * (vx * vx + vy * vy);
	if (m->kind == PLENUM_MODEL_DRIVEN)
		*damping += m->mass * (vx * (g[0] * vx + g[1] * vy) + vy * (g[1] * vx + g[2] * vy));
}

double plenum_model_pendulum_energy(const plenum_model *m, double x, double y, double vx,
                                    double vy)
{
	return 0.5 * m->mass * (vx * vx + vy * vy) + 0.5 * m->mass * m->w2 * (x * x + y * y);
}

/* The driven jet's profile without the lean, integrated from rho out to its
 * support's edge (Simpson's rule on 64 intervals): the hill whose slope it
 * is.  The lean makes the field not conservative, so the driven model's
 * energy is this potential's, and it changes as the jets work. */
static double driven_profile(const plenum_model *m, size_t j, double rho)
{
	(void)j;
	double u = rho * m->pinv;
	return u * plenum_profile_at_((const double (*)[4])m->prof, u);
}

static double driven_hill(const plenum_model *m, size_t j, double rho)
{
	double edge = sqrt(m->sup2);
	if (!(rho < edge))
		return 0.0;
	enum { N = 64 };
	double h = (edge - rho) / N, sum = driven_profile(m, j, rho) + driven_profile(m, j, edge);
	for (int i = 1; i < N; i++)
		sum += (i % 2 ? 4.0 : 2.0) * driven_profile(m, j, rho + i * h);
	return sum * h / 3.0;
}

/* The physical model's hill per newton of push: the profile integrated
 * from rho out to its last offset, in closed form: the cells beyond
 * rho's whole, and the rest of rho's own. */
static double push_hill(const plenum_model *m, double rho)
{
	double u = rho * m->pinv;
	if (!(u < PLENUM_PROFILE_CELLS))
		return 0.0;
	int k = (int)u;
	double t = u - (double)k;
	return (m->ptail[k] - plenum_profile_integral_(m->prof[k], k, t)) / m->pinv;
}

double plenum_model_potential(const plenum_model *m, double x, double y)
{
	double v = 0.5 * m->mass * m->w2 * (x * x + y * y);
	uint32_t cnt;
	const uint32_t *list = plenum_model_cell(m, x, y, &cnt);
	for (uint32_t i = 0; i < cnt; i++) {
		uint32_t j = list[i];
		double dx = x - m->hx[j], dy = y - m->hy[j];
		double d2 = dx * dx + dy * dy;
		if (m->kind == PLENUM_MODEL_DRIVEN) {
			v += m->ha[j] * m->mass * driven_hill(m, j, sqrt(d2));
		} else if (m->kind == PLENUM_MODEL_PHYSICAL) {
			if (d2 < m->hsup2[j])
				v += m->ha[j] * m->mass * push_hill(m, sqrt(d2));
		} else if (d2 < m->rc2) {
			/* The paper's V_i = -F_i (r_cone - rho): a cone-shaped well. */
			double fs = m->ha[j] * m->mass;
			v += fs * (m->rc - sqrt(d2));
		}
	}
	return v;
}

double plenum_model_energy(const plenum_model *m, double x, double y, double vx, double vy)
{
	return 0.5 * m->mass * (vx * vx + vy * vy) + plenum_model_potential(m, x, y);
}

double plenum_model_reach(const plenum_model *m, double e)
{
	double bound = e + (m->kind == PLENUM_MODEL_PAPER ? m->wells : 0.0);
	if (!(bound > 0.0))
		return 0.0;
	return sqrt(2.0 * bound / (m->mass * m->w2));
}

int plenum_model_hole_acts(const plenum_model *m, size_t i, double x, double y)
{
	double dx = x - m->hx[i], dy = y - m->hy[i];
	double d2 = dx * dx + dy * dy;
	if (m->kind != PLENUM_MODEL_PHYSICAL)
		return d2 < m->rc2;
	/* plenum_model_push_'s test: within the profile's cells. */
	return d2 < m->hsup2[i] && sqrt(d2) * m->pinv < PLENUM_PROFILE_CELLS;
}
