/* src/design/design.c: the design model, its defaults (the paper's Appendix V and
 * the built device), the air supply and validation.  Spacing is checked by
 * sorting holes into cells of the spacing's size, so the cost grows as
 * n log n, not n^2. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "plenum/common.h"
#include "plenum/design.h"
#include "plenum/drill.h"
#include "plenum/units.h"
#include "util/common_internal.h"
#include "util/names_internal.h"

#define PI 3.14159265358979323846

static const char *const shape_names[] = {[PLENUM_REGION_RECTANGLE] = "rectangle",
                                          [PLENUM_REGION_DISC] = "disc"};
static const char *const supply_names[] = {[PLENUM_SUPPLY_PRESSURE] = "pressure",
                                           [PLENUM_SUPPLY_FLOW] = "flow"};

const char *plenum_region_shape_to_string(plenum_region_shape s)
{
	return PLENUM_NAME_OF_(shape_names, s, "rectangle");
}

int plenum_region_shape_from_string(plenum_region_shape *out, const char *s)
{
	int i = PLENUM_NAME_INDEX_(shape_names, s, PLENUM_NAME_EXACT);
	if (i < 0)
		return plenum_error(PLENUM_EINPUT, "'%s' is not a region shape: use rectangle or disc",
		                    s ? s : "");
	*out = (plenum_region_shape)i;
	return 0;
}

const char *plenum_supply_to_string(plenum_supply s)
{
	return PLENUM_NAME_OF_(supply_names, s, "pressure");
}

int plenum_supply_from_string(plenum_supply *out, const char *s)
{
	int i = PLENUM_NAME_INDEX_(supply_names, s, PLENUM_NAME_EXACT);
	if (i < 0)
		return plenum_error(PLENUM_EINPUT, "'%s' is not an air supply: use pressure or flow",
		                    s ? s : "");
	*out = (plenum_supply)i;
	return 0;
}

static const char *const units_names[] = {[PLENUM_UNITS_MM] = "mm", [PLENUM_UNITS_IN] = "in"};

const char *plenum_units_to_string(plenum_units u)
{
	return PLENUM_NAME_OF_(units_names, u, "mm");
}

int plenum_units_from_string(plenum_units *out, const char *s)
{
	int i = PLENUM_NAME_INDEX_(units_names, s, PLENUM_NAME_EXACT);
	if (i < 0)
		return plenum_error(PLENUM_EINPUT, "'%s' is not a unit for a design's lengths: use in or mm",
		                    s ? s : "");
	*out = (plenum_units)i;
	return 0;
}

void plenum_unit_of_text(char unit[PLENUM_UNIT_NAME_MAX], const char *text)
{
	size_t n = strlen(text);
	while (n && (text[n - 1] == ' ' || text[n - 1] == '\t'))
		n--;
	size_t e = n;
	/* a unit is letters, digits after its first letter ("mmH2O") */
	while (e && ((text[e - 1] >= 'a' && text[e - 1] <= 'z') || (text[e - 1] >= 'A' && text[e - 1] <= 'Z') ||
	             (text[e - 1] >= '0' && text[e - 1] <= '9')))
		e--;
	while (e < n && !((text[e] >= 'a' && text[e] <= 'z') || (text[e] >= 'A' && text[e] <= 'Z')))
		e++;
	/* "1e3mm": the exponent's e is the number's */
	if (e < n && (text[e] == 'e' || text[e] == 'E') && e + 1 < n && text[e + 1] >= '0' && text[e + 1] <= '9') {
		e++;
		while (e < n && !((text[e] >= 'a' && text[e] <= 'z') || (text[e] >= 'A' && text[e] <= 'Z')))
			e++;
	}
	if (n - e >= PLENUM_UNIT_NAME_MAX)
		e = n;
	memcpy(unit, text + e, n - e);
	unit[n - e] = '\0';
}

void plenum_design_init(plenum_design *d)
{
	memset(d, 0, sizeof *d);
	snprintf(d->name, sizeof d->name, "default");
	d->sheet.width = 9 * PLENUM_INCH;
	d->sheet.height = 9 * PLENUM_INCH;
	d->sheet.thickness = 0.125 * PLENUM_INCH;
	/* Most of the built device's lengths are inches (the sheet, the patch,
	 * the spacing, the stock; the pendulum's 445 mm and 19 mm are not). */
	d->units = PLENUM_UNITS_IN;
	snprintf(d->sheet.material, sizeof d->sheet.material, "polycarbonate");
	d->region.shape = PLENUM_REGION_RECTANGLE;
	d->region.width = 4 * PLENUM_INCH;
	d->region.height = 4 * PLENUM_INCH;
	d->region.radius = 2 * PLENUM_INCH;
	d->min_spacing = 0.4 * PLENUM_INCH;
	plenum_drill_set_clear(&d->drills);
	plenum_drill_set_add_range(&d->drills, 40, 25);
	d->max_drills = 0;
	d->pendulum.length = 0.445;
	d->pendulum.mass = 0.009;
	d->pendulum.cone_radius = 0.019;
	d->pendulum.cone_half_angle = 30 * PI / 180;
	d->pendulum.rod_mass = PLENUM_ROD_MASS_DEFAULT(d->pendulum.mass);
	/* The built device: the paper's compressor of about 3 cfm behind a
	 * valve, so the plenum pressure is a setting up to what the holes let
	 * the compressor hold. */
	d->air.supply = PLENUM_SUPPLY_FLOW;
	d->air.plenum_pressure = 102500;
	d->air.ambient_pressure = 101000;
	d->air.density = 1.225;
	d->air.gravity = 9.8;
	d->air.flow = 3 * 0.028316846592 / 60; /* 3 cfm, the paper's compressor */
	d->air.discharge = PLENUM_JET_CD_CFD;
	d->air.jet_factor = 1.0;
	d->prior = (plenum_prior)PLENUM_PRIOR_INIT;
	d->provenance.j_in_sample = NAN;
	d->provenance.j_held_out = NAN;
}

void plenum_design_init_paper_simulation(plenum_design *d)
{
	plenum_design_init(d);
	snprintf(d->name, sizeof d->name, "paper-simulation");
	/* The paper's simulation program places holes in a 0.25 m disc with a
	 * spacing of 0.2 of its radius; a sheet that holds the disc. */
	d->region.shape = PLENUM_REGION_DISC;
	d->region.radius = 0.25;
	d->min_spacing = 0.05;
	d->sheet.width = 0.6;
	d->sheet.height = 0.6;
	d->units = PLENUM_UNITS_MM;
	/* Appendix V's fixed 1500 Pa on a point mass, as the program has it. */
	d->air.supply = PLENUM_SUPPLY_PRESSURE;
	d->pendulum.rod_mass = 0.0;
}

void plenum_design_free(plenum_design *d)
{
	free(d->holes);
	d->holes = NULL;
	d->nholes = d->cap = 0;
}

int plenum_design_copy(plenum_design *out, const plenum_design *src)
{
	*out = *src;
	out->holes = NULL;
	out->nholes = out->cap = 0;
	if (src->nholes) {
		out->holes = malloc(src->nholes * sizeof *out->holes);
		if (!out->holes)
			return plenum_error(PLENUM_ENOMEM, "out of memory");
		memcpy(out->holes, src->holes, src->nholes * sizeof *out->holes);
		out->nholes = out->cap = src->nholes;
	}
	return 0;
}

int plenum_design_add_hole(plenum_design *d, int id, double x, double y, int drill)
{
	if (d->nholes >= PLENUM_HOLES_MAX)
		return plenum_error(PLENUM_EINPUT, "more than %d holes", PLENUM_HOLES_MAX);
	if (d->nholes == d->cap) {
		size_t cap = d->cap ? d->cap * 2 : 32;
		plenum_hole *h = realloc(d->holes, cap * sizeof *h);
		if (!h)
			return plenum_error(PLENUM_ENOMEM, "out of memory");
		d->holes = h;
		d->cap = cap;
	}
	d->holes[d->nholes++] = (plenum_hole){id, x, y, drill};
	return 0;
}

void plenum_design_clear_holes(plenum_design *d)
{
	d->nholes = 0;
}

const plenum_hole *plenum_design_find_hole(const plenum_design *d, int id)
{
	for (size_t i = 0; i < d->nholes; i++)
		if (d->holes[i].id == id)
			return &d->holes[i];
	return NULL;
}

double plenum_hole_diameter(const plenum_hole *h)
{
	return plenum_drill_diameter(h->drill);
}

int plenum_design_next_id(const plenum_design *d)
{
	int m = 0;
	for (size_t i = 0; i < d->nholes; i++)
		if (d->holes[i].id > m)
			m = d->holes[i].id;
	return m + 1;
}

int plenum_region_contains(const plenum_region *reg, double x, double y, double r)
{
	if (reg->shape == PLENUM_REGION_DISC)
		return hypot(x, y) + r <= reg->radius;
	return fabs(x) + r <= reg->width / 2 && fabs(y) + r <= reg->height / 2;
}

double plenum_region_area(const plenum_region *reg)
{
	if (reg->shape == PLENUM_REGION_DISC)
		return PI * reg->radius * reg->radius;
	return reg->width * reg->height;
}

void plenum_region_half_extent(const plenum_region *reg, double *hx, double *hy)
{
	if (reg->shape == PLENUM_REGION_DISC) {
		*hx = *hy = reg->radius;
	} else {
		*hx = reg->width / 2;
		*hy = reg->height / 2;
	}
}

double plenum_jet_discharge_ratio(double dia)
{
	/* The study's Cd of #40, #32 and #25 at 130 Pa (the mean over the
	 * offsets, data/jet-force.tsv) over #32's, linear in the diameter
	 * between them and held outside. */
	static const double dd[3] = {0.098 * 0.0254, 0.116 * 0.0254, 0.1495 * 0.0254};
	static const double cd[3] = {0.7030, PLENUM_JET_CD_CFD, 0.7295};
	double c;
	if (!(dia > dd[0]))
		c = cd[0];
	else if (dia < dd[1])
		c = cd[0] + (cd[1] - cd[0]) * (dia - dd[0]) / (dd[1] - dd[0]);
	else if (dia < dd[2])
		c = cd[1] + (cd[2] - cd[1]) * (dia - dd[1]) / (dd[2] - dd[1]);
	else
		c = cd[2];
	return c / PLENUM_JET_CD_CFD;
}

double plenum_design_plenum_pressure(const plenum_design *d)
{
	const plenum_air *a = &d->air;
	if (a->supply != PLENUM_SUPPLY_FLOW)
		return a->plenum_pressure;
	/* Orifice equation for the open holes in parallel:
	 * Q = sum Cd_i A_i sqrt(2 dP / rho), so dP = rho/2 (Q / sum Cd_i A_i)^2,
	 * each hole's Cd the design's times its drill's ratio to #32's. */
	double area = 0;
	for (size_t i = 0; i < d->nholes; i++) {
		double dia = plenum_hole_diameter(&d->holes[i]);
		area += PI * dia * dia / 4 * plenum_jet_discharge_ratio(dia);
	}
	if (!(area > 0) || !(a->discharge > 0))
		return a->ambient_pressure; /* nothing open: no jets to feed */
	double v = a->flow / (a->discharge * area);
	return a->ambient_pressure + 0.5 * a->density * v * v;
}

void plenum_design_capacity(const plenum_design *d, size_t *upper, size_t *lattice)
{
	double s = d->min_spacing;
	int small[PLENUM_DRILL_CODE_MAX];
	double r = plenum_drill_set_by_diameter(&d->drills, small) ? plenum_drill_diameter(small[0]) / 2 : 0;
	double hx, hy;
	plenum_region_half_extent(&d->region, &hx, &hy);
	if (!(s > 0)) {
		if (upper)
			*upper = (size_t)-1;
		if (lattice)
			*lattice = (size_t)-1;
		return;
	}
	if (upper) {
		/* Centres lie in the region eroded by r; disjoint discs of radius
		 * s/2 around them lie in that set dilated by s/2, and discs cover
		 * at most pi/sqrt(12) of any area (Thue). */
		double area;
		if (d->region.shape == PLENUM_REGION_DISC) {
			double R = d->region.radius - r + s / 2;
			area = R > 0 ? PI * R * R : 0;
		} else {
			double w = 2 * (hx - r) + s, h = 2 * (hy - r) + s;
			area = (w > 0 && h > 0) ? w * h : 0;
		}
		if (d->region.shape == PLENUM_REGION_DISC ? d->region.radius < r
		                                          : (hx < r || hy < r))
			area = 0;
		double n = area * (PI / sqrt(12.0)) / (PI * s * s / 4);
		/* NaN (an infinite spacing over an infinite region) bounds nothing */
		*upper = !(n <= 1e12) ? (size_t)1e12 : (size_t)floor(n + 1e-9);
	}
	if (lattice) {
		/* Hexagonal lattice at exactly the spacing, centred on the origin. */
		size_t count = 0;
		double dy = s * sqrt(3.0) / 2;
		double frows = floor(hy / dy) + 1, fcols = floor(hx / s) + 2;
		if (!(frows <= 100000 && fcols <= 100000)) { /* also NaN: no cast */
			*lattice = (size_t)-1;
		} else {
			long rows = frows > 0 ? (long)frows : 0, cols = fcols > 0 ? (long)fcols : 0;
			for (long j = -rows; j <= rows; j++) {
				double off = (j & 1) ? s / 2 : 0;
				for (long i = -cols; i <= cols; i++)
					if (plenum_region_contains(&d->region, i * s + off, j * dy, r))
						count++;
			}
			*lattice = count;
		}
	}
}

/* ---- validation ---- */

static int add_violation(plenum_violations *v, plenum_violation_kind kind, int a, int b,
                         double amount, const char *fmt, ...)
	__attribute__((format(printf, 6, 7)));

static int add_violation(plenum_violations *v, plenum_violation_kind kind, int a, int b,
                         double amount, const char *fmt, ...)
{
	if (v->count >= PLENUM_VIOLATIONS_MAX) {
		v->dropped++;
		return 0;
	}
	if (v->count == v->cap) {
		size_t cap = v->cap ? v->cap * 2 : 16;
		plenum_violation *p = realloc(v->items, cap * sizeof *p);
		if (!p)
			return plenum_error(PLENUM_ENOMEM, "out of memory");
		v->items = p;
		v->cap = cap;
	}
	plenum_violation *x = &v->items[v->count++];
	x->kind = kind;
	x->hole_a = a;
	x->hole_b = b;
	x->amount = amount;
	va_list ap;
	va_start(ap, fmt);
	char line[sizeof x->message];
	vsnprintf(line, sizeof line, fmt, ap);
	va_end(ap);
	memcpy(x->message, line, sizeof line);
	return 0;
}

/* "0.310 in (7.87 mm)" */
static const char *len_text(char *buf, size_t n, double m)
{
	snprintf(buf, n, "%.3f in (%.2f mm)", m / PLENUM_INCH, m * 1000);
	return buf;
}

static int check_positive(plenum_violations *v, double x, const char *what, const char *unit,
                          double scale)
{
	if (!isfinite(x))
		return add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, x,
		                     "%s is not a finite number", what);
	if (!(x > 0))
		return add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, x,
		                     "%s must be positive (it is %g %s)", what, x * scale, unit);
	return 0;
}

static int validate_parameters(const plenum_design *d, plenum_violations *v)
{
	int rc = 0;
	const double mm = 1000;
	rc |= check_positive(v, d->sheet.width, "sheet width", "mm", mm);
	rc |= check_positive(v, d->sheet.height, "sheet height", "mm", mm);
	rc |= check_positive(v, d->sheet.thickness, "sheet thickness", "mm", mm);
	if (d->region.shape == PLENUM_REGION_DISC) {
		rc |= check_positive(v, d->region.radius, "array radius", "mm", mm);
		if (isfinite(d->region.radius) && isfinite(d->sheet.width) && isfinite(d->sheet.height) &&
		    (2 * d->region.radius > d->sheet.width || 2 * d->region.radius > d->sheet.height))
			rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, 0,
			                    "the array disc (diameter %.1f mm) does not fit on the %.1f mm x %.1f mm sheet: "
			                    "enlarge the sheet or shrink the disc",
			                    2 * d->region.radius * mm, d->sheet.width * mm, d->sheet.height * mm);
	} else {
		rc |= check_positive(v, d->region.width, "array width", "mm", mm);
		rc |= check_positive(v, d->region.height, "array height", "mm", mm);
		if (d->region.width > d->sheet.width || d->region.height > d->sheet.height)
			rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, 0,
			                    "the %.1f mm x %.1f mm array does not fit on the %.1f mm x %.1f mm sheet: "
			                    "enlarge the sheet to at least the array or shrink the array",
			                    d->region.width * mm, d->region.height * mm,
			                    d->sheet.width * mm, d->sheet.height * mm);
	}
	if (!isfinite(d->min_spacing) || d->min_spacing < 0)
		rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, d->min_spacing,
		                    "minimum spacing must be zero or more (it is %g mm)", d->min_spacing * mm);
	if (d->drills.count == 0)
		rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, 0,
		                    "the design allows no drill: list the drills holes may take "
		                    "(drills=\"#40-#25\")");
	for (size_t i = 0; i < d->drills.count; i++)
		if (!plenum_drill_is_known(d->drills.code[i]))
			rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, d->drills.code[i],
			                    "the design's drill list holds the unknown drill code %d",
			                    d->drills.code[i]);
	{
		int by[PLENUM_DRILL_CODE_MAX];
		size_t nd = plenum_drill_set_by_diameter(&d->drills, by);
		double hx, hy;
		plenum_region_half_extent(&d->region, &hx, &hy);
		double r = nd ? plenum_drill_diameter(by[0]) / 2 : 0;
		char name[PLENUM_DRILL_NAME_MAX];
		if (nd && r > 0 && hx > 0 && hy > 0 && !plenum_region_contains(&d->region, 0, 0, r))
			rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, 2 * r,
			                    "no drill of the list fits in the array: the smallest, %s "
			                    "(%.2f mm), is wider than the region; list smaller drills",
			                    plenum_drill_name(name, sizeof name, by[0]), 2 * r * 1e3);
	}
	if (d->max_drills < 0)
		rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, d->max_drills,
		                    "max-drills must be 1 or more (it is %d)", d->max_drills);
	rc |= check_positive(v, d->pendulum.length, "pendulum length", "m", 1);
	rc |= check_positive(v, d->pendulum.mass, "pendulum mass", "kg", 1);
	double rm = d->pendulum.rod_mass;
	if (!isfinite(rm) || rm < 0 || (d->pendulum.mass > 0 && isfinite(d->pendulum.mass) && rm > d->pendulum.mass))
		rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, rm,
		                    "rod mass (%g g) must lie between 0 and the pendulum's mass (%g g)",
		                    rm * 1e3, d->pendulum.mass * 1e3);
	rc |= check_positive(v, d->pendulum.cone_radius, "cone radius", "mm", mm);
	double ha = d->pendulum.cone_half_angle;
	if (!isfinite(ha) || !(ha > 0) || !(ha < PI / 2))
		rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, ha,
		                    "cone half-angle must lie strictly between 0 and 90 deg (it is %g deg)",
		                    ha * 180 / PI);
	rc |= check_positive(v, d->air.ambient_pressure, "ambient pressure", "Pa", 1);
	rc |= check_positive(v, d->air.density, "air density", "kg/m3", 1);
	rc |= check_positive(v, d->air.gravity, "gravity", "m/s2", 1);
	double cd = d->air.discharge;
	if (!isfinite(cd) || !(cd > 0) || cd > 1)
		rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, cd,
		                    "discharge coefficient must lie in (0, 1] (it is %g)", cd);
	const plenum_calibration *cal = &d->calibration;
	if (cal->present) {
		if (!isfinite(cal->pressure) || !(cal->pressure > 0))
			rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, cal->pressure,
			                    "calibration pressure must be above ambient (it is %g Pa)",
			                    cal->pressure);
		if (!isfinite(cal->deflection) || !(cal->deflection > 0))
			rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, cal->deflection,
			                    "calibration deflection must be positive (it is %g mm)",
			                    cal->deflection * mm);
		if (!isfinite(cal->halving) || cal->halving < 0)
			rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, cal->halving,
			                    "calibration halving must be a positive number of swings (it is %g)",
			                    cal->halving);
	}
	if (cal->open) {
		if (!isfinite(cal->open_lo) || !(cal->open_lo > 0) || !isfinite(cal->open_hi) ||
		    !(cal->open_hi >= cal->open_lo))
			rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, cal->open_lo,
			                    "calibration open-valve pressure must be above ambient, its high "
			                    "at least its low (it is %g-%g Pa)", cal->open_lo, cal->open_hi);
		if (!isfinite(cal->open_area) || !(cal->open_area > 0))
			rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, cal->open_area,
			                    "calibration open area must be positive (it is %g mm2)",
			                    cal->open_area * 1e6);
	}
	if (d->air.supply == PLENUM_SUPPLY_FLOW) {
		rc |= check_positive(v, d->air.flow, "air flow", "m3/s", 1);
	} else {
		double p = d->air.plenum_pressure, pa = d->air.ambient_pressure;
		if (!isfinite(p))
			rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, p,
			                    "plenum pressure is not a finite number");
		else if (isfinite(pa) && !(p > pa))
			rc |= add_violation(v, PLENUM_VIOLATION_PARAMETER, 0, 0, p - pa,
			                    "plenum pressure (%g Pa) must be above ambient pressure (%g Pa)", p, pa);
	}
	return rc < 0 ? PLENUM_ENOMEM : 0;
}

static int validate_hole(const plenum_design *d, const plenum_hole *h, plenum_violations *v)
{
	char a[64], b[64];
	int rc = 0;
	if (!isfinite(h->x) || !isfinite(h->y))
		return add_violation(v, PLENUM_VIOLATION_OUTSIDE_SHEET, h->id, 0, INFINITY,
		                     "hole %d has a position that is not a finite number", h->id);
	double dia = plenum_drill_diameter(h->drill);
	char list[1024], name[PLENUM_DRILL_NAME_MAX];
	plenum_drill_name(name, sizeof name, h->drill);
	int listed = plenum_drill_set_contains(&d->drills, h->drill);
	if ((dia == 0 || !listed) && plenum_drill_set_format(list, sizeof list, &d->drills) < 0)
		snprintf(list, sizeof list, "(%zu drills)", d->drills.count);
	if (dia == 0) {
		rc |= add_violation(v, PLENUM_VIOLATION_DRILL_UNKNOWN, h->id, 0, h->drill,
		                    "hole %d: drill %s is unknown: number drills run from #1 to #80, "
		                    "letter drills from A to Z, fractional-inch drills from 1/64in to 1in, "
		                    "metric drills from 0.1mm to 15.5mm; the allowed drills are %s",
		                    h->id, name, list);
	} else if (!listed && d->drills.count) {
		int near = plenum_drill_set_nearest(&d->drills, dia, NULL);
		char nn[PLENUM_DRILL_NAME_MAX];
		rc |= add_violation(v, PLENUM_VIOLATION_DRILL_RANGE, h->id, 0, h->drill,
		                    "hole %d (%s) is outside the allowed %s: nearest allowed %s "
		                    "(%.4f in, %.2f mm; the hole is %.4f in); " PLENUM_DRILL_WIDEN_HINT,
		                    h->id, name, list, plenum_drill_name(nn, sizeof nn, near),
		                    plenum_drill_inches(near), plenum_drill_diameter(near) * 1000,
		                    plenum_drill_inches(h->drill));
	}
	double r = dia / 2;
	/* The whole circle must lie on the sheet, then in the array region.
	 * The way out is the shortest move that brings it inside. */
	double hx = d->sheet.width / 2 - r, hy = d->sheet.height / 2 - r;
	double ox = fabs(h->x) - hx, oy = fabs(h->y) - hy;
	if (ox > 0 || oy > 0) {
		double move = hypot(ox > 0 ? ox : 0, oy > 0 ? oy : 0);
		return rc | add_violation(v, PLENUM_VIOLATION_OUTSIDE_SHEET, h->id, 0, move,
		                          "hole %d at (%.3f in, %.3f in) is off the sheet: move it %s toward the centre",
		                          h->id, h->x / PLENUM_INCH, h->y / PLENUM_INCH,
		                          len_text(a, sizeof a, move));
	}
	if (!plenum_region_contains(&d->region, h->x, h->y, r)) {
		double move;
		if (d->region.shape == PLENUM_REGION_DISC) {
			move = hypot(h->x, h->y) + r - d->region.radius;
			snprintf(b, sizeof b, "%.3f in radius disc", d->region.radius / PLENUM_INCH);
		} else {
			double ex = fabs(h->x) + r - d->region.width / 2;
			double ey = fabs(h->y) + r - d->region.height / 2;
			move = hypot(ex > 0 ? ex : 0, ey > 0 ? ey : 0);
			snprintf(b, sizeof b, "%.3f in x %.3f in array", d->region.width / PLENUM_INCH,
			         d->region.height / PLENUM_INCH);
		}
		rc |= add_violation(v, PLENUM_VIOLATION_OUTSIDE_REGION, h->id, 0, move,
		                    "hole %d (%s) at (%.3f in, %.3f in) reaches %s outside the %s: "
		                    "move it that far toward the centre",
		                    h->id, name, h->x / PLENUM_INCH, h->y / PLENUM_INCH,
		                    len_text(a, sizeof a, move), b);
	}
	return rc;
}

typedef struct {
	long long cx, cy;
	size_t index;
} cell_entry;

static int cell_cmp(const void *pa, const void *pb)
{
	const cell_entry *a = pa, *b = pb;
	if (a->cx != b->cx)
		return a->cx < b->cx ? -1 : 1;
	if (a->cy != b->cy)
		return a->cy < b->cy ? -1 : 1;
	return a->index < b->index ? -1 : a->index > b->index;
}

typedef struct {
	size_t a, b;
	double dist;
} close_pair;

static int pair_cmp(const void *pa, const void *pb)
{
	const close_pair *a = pa, *b = pb;
	if (a->a != b->a)
		return a->a < b->a ? -1 : 1;
	return a->b < b->b ? -1 : a->b > b->b;
}

/* Pairs closer than the spacing, found through cells of the spacing's size:
 * only holes in the same or a neighbouring cell can be too close. */
static int validate_spacing(const plenum_design *d, plenum_violations *v)
{
	double s = d->min_spacing;
	if (!(s > 0) || d->nholes < 2)
		return 0;
	int rc = 0;
	size_t n = 0, npairs = 0, cap = 0, found = 0;
	close_pair *pairs = NULL;
	cell_entry *cells = malloc(d->nholes * sizeof *cells);
	if (!cells)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	/* Holes far off any sheet are reported already and kept out of the
	 * cells, so that cell indices cannot overflow.  Cells are at least 1 nm
	 * (no smaller than the spacing, so neighbours still suffice) and so
	 * reach out to 1e6 m whatever the spacing. */
	double cell = s > 1e-9 ? s : 1e-9;
	double far = 1e15 * cell;
	for (size_t i = 0; i < d->nholes; i++) {
		const plenum_hole *h = &d->holes[i];
		if (!isfinite(h->x) || !isfinite(h->y) || fabs(h->x) > far || fabs(h->y) > far)
			continue;
		cells[n++] = (cell_entry){(long long)floor(h->x / cell), (long long)floor(h->y / cell), i};
	}
	qsort(cells, n, sizeof *cells, cell_cmp);
	const size_t found_max = 4 * (size_t)PLENUM_VIOLATIONS_MAX;
	for (size_t k = 0; k < n && found < found_max; k++) {
		const cell_entry *e = &cells[k];
		const plenum_hole *hi = &d->holes[e->index];
		for (long long dx = 0; dx <= 1; dx++) {
			for (long long dy = -1; dy <= 1; dy++) {
				if (dx == 0 && dy < 0)
					continue; /* each neighbouring cell pair is visited once */
				cell_entry key = {e->cx + dx, e->cy + dy, 0};
				/* first entry of that cell */
				size_t lo = 0, hi2 = n;
				while (lo < hi2) {
					size_t mid = lo + (hi2 - lo) / 2;
					if (cell_cmp(&cells[mid], &key) < 0)
						lo = mid + 1;
					else
						hi2 = mid;
				}
				for (size_t m = lo; m < n && cells[m].cx == key.cx && cells[m].cy == key.cy; m++) {
					if (dx == 0 && dy == 0 && m <= k)
						continue;
					const plenum_hole *hj = &d->holes[cells[m].index];
					double dist = hypot(hi->x - hj->x, hi->y - hj->y);
					if (!(dist < s))
						continue;
					found++;
					if (npairs == cap) {
						size_t nc = cap ? cap * 2 : 64;
						close_pair *p = realloc(pairs, nc * sizeof *p);
						if (!p) {
							rc = plenum_error(PLENUM_ENOMEM, "out of memory");
							goto done;
						}
						pairs = p;
						cap = nc;
					}
					size_t a = e->index, b = cells[m].index;
					pairs[npairs++] = (close_pair){a < b ? a : b, a < b ? b : a, dist};
					if (found >= found_max)
						goto enough;
				}
			}
		}
	}
enough:
	if (npairs)
		qsort(pairs, npairs, sizeof *pairs, pair_cmp);
	for (size_t i = 0; i < npairs && rc == 0; i++) {
		const plenum_hole *a = &d->holes[pairs[i].a], *b = &d->holes[pairs[i].b];
		double dist = pairs[i].dist, short_by = s - dist;
		char t1[64], t2[64], t3[64];
		if (dist == 0)
			rc = add_violation(v, PLENUM_VIOLATION_SPACING, a->id, b->id, short_by,
			                   "holes %d and %d are at the same place (%.3f in, %.3f in), %s needed: "
			                   "remove one or move it %s",
			                   a->id, b->id, a->x / PLENUM_INCH, a->y / PLENUM_INCH,
			                   len_text(t2, sizeof t2, s), len_text(t3, sizeof t3, short_by));
		else
			rc = add_violation(v, PLENUM_VIOLATION_SPACING, a->id, b->id, short_by,
			                   "holes %d and %d are %s apart, %s needed: move one %s",
			                   a->id, b->id, len_text(t1, sizeof t1, dist),
			                   len_text(t2, sizeof t2, s), len_text(t3, sizeof t3, short_by));
	}
	if (found >= found_max)
		v->dropped += 1; /* at least one more pair was not even counted */
done:
	free(pairs);
	free(cells);
	return rc;
}

typedef struct {
	int id;
	size_t index;
} id_entry;

static int id_cmp(const void *pa, const void *pb)
{
	const id_entry *a = pa, *b = pb;
	if (a->id != b->id)
		return a->id < b->id ? -1 : 1;
	return a->index < b->index ? -1 : a->index > b->index;
}

static int validate_ids(const plenum_design *d, plenum_violations *v)
{
	if (d->nholes < 2)
		goto nonpositive;
	id_entry *ids = malloc(d->nholes * sizeof *ids);
	if (!ids)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	for (size_t i = 0; i < d->nholes; i++)
		ids[i] = (id_entry){d->holes[i].id, i};
	qsort(ids, d->nholes, sizeof *ids, id_cmp);
	int rc = 0;
	for (size_t i = 1; i < d->nholes && rc == 0; i++)
		if (ids[i].id == ids[i - 1].id)
			rc = add_violation(v, PLENUM_VIOLATION_DUPLICATE_ID, ids[i].id, ids[i].id, 0,
			                   "two holes have the id %d: give one the id %d", ids[i].id,
			                   plenum_design_next_id(d));
	free(ids);
	if (rc < 0)
		return rc;
nonpositive:
	for (size_t i = 0; i < d->nholes; i++)
		if (d->holes[i].id <= 0 &&
		    add_violation(v, PLENUM_VIOLATION_DUPLICATE_ID, d->holes[i].id, 0, 0,
		                  "hole ids must be positive; hole %zu has id %d", i + 1, d->holes[i].id) < 0)
			return PLENUM_ENOMEM;
	return 0;
}

/* A layout may use at most max_drills distinct drills: each is a tool
 * change, and a maker may own only a few. */
static int validate_drill_count(const plenum_design *d, plenum_violations *out)
{
	if (d->max_drills <= 0)
		return 0;
	plenum_drill_set used;
	plenum_drill_set_clear(&used);
	for (size_t i = 0; i < d->nholes; i++)
		if (plenum_drill_is_known(d->holes[i].drill))
			plenum_drill_set_add(&used, d->holes[i].drill);
	if (used.count <= (size_t)d->max_drills)
		return 0;
	char list[1024];
	if (plenum_drill_set_format(list, sizeof list, &used) < 0)
		snprintf(list, sizeof list, "...");
	return add_violation(out, PLENUM_VIOLATION_DRILL_COUNT, 0, 0, (double)used.count,
	                     "the holes use %zu distinct drills (%s), more than the design's "
	                     "max-drills %d: give the holes of %zu of them drills already used",
	                     used.count, list, d->max_drills, used.count - (size_t)d->max_drills);
}

static int validate_all(const plenum_design *d, plenum_violations *out)
{
	int rc;
	if ((rc = validate_parameters(d, out)) < 0)
		return rc;
	if ((rc = validate_ids(d, out)) < 0)
		return rc;
	for (size_t i = 0; i < d->nholes; i++)
		if ((rc = validate_hole(d, &d->holes[i], out)) < 0)
			return rc;
	size_t upper;
	plenum_design_capacity(d, &upper, NULL);
	if (d->nholes > upper && d->min_spacing > 0) {
		char t[64];
		if ((rc = add_violation(out, PLENUM_VIOLATION_SPACING, 0, 0, (double)(d->nholes - upper),
		                        "%zu holes cannot keep %s apart in this array: at most %zu fit; "
		                        "remove %zu or lower the spacing",
		                        d->nholes, len_text(t, sizeof t, d->min_spacing), upper,
		                        d->nholes - upper)) < 0)
			return rc;
	}
	if ((rc = validate_drill_count(d, out)) < 0)
		return rc;
	return validate_spacing(d, out);
}

int plenum_design_validate(const plenum_design *d, plenum_violations *out)
{
	/* Messages print numbers with a decimal point whatever the locale. */
	locale_t old = plenum_c_locale_push();
	int rc = validate_all(d, out);
	plenum_c_locale_pop(old);
	return rc;
}

/* The problems a refusal names; the rest are counted. */
#define GATE_SHOWN 3

int plenum_design_require_valid(const plenum_design *d, plenum_violations *out)
{
	plenum_violations local = PLENUM_VIOLATIONS_INIT, *v = out ? out : &local;
	int rc = plenum_design_validate(d, v);
	size_t total = v->count + v->dropped;
	if (rc == 0 && total == 1) {
		rc = plenum_error(PLENUM_EINVALID, "design '%s' is invalid: %s", d->name,
		                  v->items[0].message);
	} else if (rc == 0 && total > 1) {
		char list[GATE_SHOWN * (sizeof v->items[0].message + 32)] = "";
		size_t shown = v->count < GATE_SHOWN ? v->count : GATE_SHOWN, n = 0;
		for (size_t k = 0; k < shown && n < sizeof list; k++)
			n += (size_t)snprintf(list + n, sizeof list - n, "%s[%zu] %s", k ? "; " : "",
			                      k + 1, v->items[k].message);
		if (total > shown)
			rc = plenum_error(PLENUM_EINVALID,
			                  "design '%s' is invalid (%zu problems): %s; and %zu more "
			                  "problems (validating the design lists them all)",
			                  d->name, total, list, total - shown);
		else
			rc = plenum_error(PLENUM_EINVALID, "design '%s' is invalid (%zu problems): %s",
			                  d->name, total, list);
	}
	if (!out || rc == PLENUM_ENOMEM)
		plenum_violations_free(v);
	return rc;
}

void plenum_violations_free(plenum_violations *v)
{
	free(v->items);
	v->items = NULL;
	v->count = v->cap = v->dropped = 0;
}
