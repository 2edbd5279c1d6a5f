/* plenum/design.h: the one document model.  A design is a drilled top sheet
 * and the physics of the pendulum above it; the simulator, the templates and
 * the G-code all read the same holes.  Lengths in m, angles in rad, SI
 * throughout.  Coordinates: origin at the sheet centre (the centre of the
 * array), +x right, +y away from the operator, seen from the drilled side. */
#ifndef PLENUM_DESIGN_H
#define PLENUM_DESIGN_H

#include <stddef.h>
#include <stdint.h>
#include "drill.h"

#ifdef __cplusplus
extern "C" {
#endif

#define PLENUM_NAME_MAX 128
#define PLENUM_HOLES_MAX 1000000 /* a design holding more is refused */

#define PLENUM_UNIT_NAME_MAX 8 /* bytes of a unit's name as typed, "mmH2O" */

typedef enum { PLENUM_REGION_RECTANGLE, PLENUM_REGION_DISC } plenum_region_shape;
const char *plenum_region_shape_to_string(plenum_region_shape s);
int plenum_region_shape_from_string(plenum_region_shape *out, const char *s);

typedef enum { PLENUM_SUPPLY_PRESSURE, PLENUM_SUPPLY_FLOW } plenum_supply;
const char *plenum_supply_to_string(plenum_supply s);
int plenum_supply_from_string(plenum_supply *out, const char *s);

typedef struct {
	double width;      /* m, 9 in */
	double height;     /* m, 9 in */
	double thickness;  /* m, 0.125 in */
	char material[64]; /* "polycarbonate" */
} plenum_sheet;

/* The region holes may occupy, centred on the sheet.  A hole's whole circle
 * must lie inside it. */
typedef struct {
	plenum_region_shape shape; /* PLENUM_REGION_RECTANGLE */
	double width;              /* m, rectangle only, 4 in */
	double height;             /* m, rectangle only, 4 in */
	double radius;             /* m, disc only, 0.25 */
} plenum_region;

/* A rigid pendulum hung from a pivot: a uniform rod whose far end carries
 * the cone, its LED and wiring as a point mass (docs/physics.md). */
typedef struct {
	double length;          /* m, pivot to cone tip, 0.445 */
	double mass;            /* kg, everything that swings, 0.009 */
	double cone_radius;     /* m, 0.019 */
	double cone_half_angle; /* rad, 30 deg */
	/* kg, the part of mass spread evenly along the rod (the rest sits at
	 * the tip), by default two thirds of mass: 0.006 */
	double rod_mass;
} plenum_pendulum;
/* The default rod mass: two thirds of the whole, written so that 9 g gives
 * 6 g to the bit. */
#define PLENUM_ROD_MASS_DEFAULT(mass) ((mass) - (mass) / 3.0)

/* The CFD study's discharge coefficient of a #32 hole at 130 Pa, the mean
 * over its offsets (docs/cfd.md, data/jet-force.tsv): the design's default. */
#define PLENUM_JET_CD_CFD 0.7196
/* A hole's discharge coefficient over #32's: the study's for #40 (0.7030),
 * #32 and #25 (0.7295), linear in the diameter (m) between them and held
 * outside.  A hole's Cd is the design's discharge times this. */
double plenum_jet_discharge_ratio(double dia);

typedef struct {
	plenum_supply supply;    /* PLENUM_SUPPLY_FLOW: the paper's compressor behind a valve */
	double plenum_pressure;  /* Pa absolute, a regulated supply's, 102500 */
	double ambient_pressure; /* Pa, 101000 */
	double density;          /* kg/m^3, 1.225 */
	double gravity;          /* m/s^2, 9.8 */
	double flow;             /* m^3/s, flow supply only; 3 cfm = 1.416e-3 */
	double discharge;        /* the #32 holes' discharge coefficient, 0.7196 (the CFD study's; orifice flow, jet force) */
	/* A factor on the derived or calibrated jet coefficient: 1 as built;
	 * the robust score's draws set it (evaluate.h).  Not written to files. */
	double jet_factor;
} plenum_air;

/* What a maker cannot know before the device is built, each drawn
 * independently for the robust score (docs/physics.md, "The prior").
 * Every one acts on all holes alike, so a draw only moves how far the
 * valve reaches in kappa. */
typedef struct {
	/* The supply's real delivery, a factor on the stated flow,
	 * log-uniform: 0.87-1.53 (2.6-4.6 cfm for the stated 3 cfm). */
	double flow_lo, flow_hi;
	/* A model factor on the derived jet coefficient, log-uniform:
	 * 1 -+ 0.443, the CFD study's own uncertainty: its mesh error (the
	 * finest two meshes differ by 8.5 %) and its largest discrepancy in
	 * verification (the 1500 Pa jet's centreline 35.8 % below the
	 * published at x/D 10), docs/cfd.md; C 0.30-0.77 about the study's
	 * 0.536. */
	double jet_lo, jet_hi;
	/* The holes' discharge coefficient, uniform: the study's 0.7196 -+
	 * 0.069, its largest miss of the published Cd (#32 at 1500 Pa). */
	double discharge_lo, discharge_hi;
	/* The rod's share of the mass, uniform: 0-1 (k moves by 2 times). */
	double rod_lo, rod_hi;
} plenum_prior;
#define PLENUM_PRIOR_INIT                                                                  \
	{.flow_lo = 0.87, .flow_hi = 1.53, .jet_lo = 0.557, .jet_hi = 1.443, .discharge_lo = 0.650, \
	 .discharge_hi = 0.789, .rod_lo = 0.0, .rod_hi = 1.0}

/* Two bench measurements that fix the jet's strength and the damping
 * (`plenum calibrate`, docs/physics.md): with every hole but one taped over
 * and that one under the rest point, the tip settles at deflection from it
 * at the manometer's pressure; with the air off, the swing's amplitude
 * halves in halving full swings. */
typedef struct {
	int present;       /* 0 when the jet is not calibrated (no deflection measured) */
	int drill;         /* drill code of the open hole */
	double pressure;   /* Pa above ambient, as the manometer reads */
	double deflection; /* m, rest point to where the tip settles */
	double halving;    /* full swings to half amplitude; 0: not measured */
	/* The units the maker typed the readings in ("inH2O", "mm"), kept when
	 * the design is written: they are a record of a measurement.  "": the
	 * writer's choice. */
	char pressure_unit[PLENUM_UNIT_NAME_MAX];
	char deflection_unit[PLENUM_UNIT_NAME_MAX];
	/* The open-valve pressure: with the valve wide open, the manometer at
	 * the finished sheet reads between open_lo and open_hi Pa above
	 * ambient (the same for a steady reading) over a tank's cycle, with
	 * holes of open_area m^2 in all open.  open is 0 when not measured. */
	int open;
	double open_lo, open_hi, open_area;
	char open_unit[PLENUM_UNIT_NAME_MAX];
} plenum_calibration;

/* Where a design came from, as `plenum optimise` records it. */
typedef struct {
	int present;          /* 0 when the design records no provenance */
	char algorithm[64];
	char version[32];     /* plenum version that wrote it */
	char base[PLENUM_NAME_MAX]; /* the name of the design it started from, or "" */
	uint64_t seed;
	long evaluations;
	double j_in_sample;   /* J on the search's release set; NaN if unknown */
	double j_held_out;    /* J on a fresh held-out release set; NaN if unknown */
	int releases;         /* release points per evaluation */
	double duration;      /* s, simulated time per release */
} plenum_provenance;

typedef struct {
	int id;     /* positive, unique within the design */
	double x;   /* m */
	double y;   /* m */
	int drill;  /* drill code (drill.h): #1-#80, A-Z, 1/64in-1in, 0.1mm-15.5mm */
} plenum_hole;

/* The unit every length of a written design is in (but the calibration's
 * readings, which keep their own). */
typedef enum {
	PLENUM_UNITS_MM, /* the default, and a tie's */
	PLENUM_UNITS_IN
} plenum_units;
const char *plenum_units_to_string(plenum_units u); /* "mm", "in" */
/* Accepts "mm" and "in"; PLENUM_EINPUT naming them otherwise. */
int plenum_units_from_string(plenum_units *out, const char *s);
/* The unit of a quantity as typed ("0.5 inH2O" gives "inH2O", "12mm"
 * "mm") into unit (PLENUM_UNIT_NAME_MAX bytes): the letters after the
 * number, "" when there are none or too many. */
void plenum_unit_of_text(char unit[PLENUM_UNIT_NAME_MAX], const char *text);

typedef struct plenum_design {
	char name[PLENUM_NAME_MAX]; /* "default" */
	char date[32];              /* ISO 8601 date the design records, or "" */
	plenum_sheet sheet;
	plenum_region region;
	double min_spacing;    /* m, centre to centre, 0.4 in */
	plenum_drill_set drills; /* the drills holes may take (a maker's own), #40-#25 */
	int max_drills;        /* distinct drills a layout may use; 0: no limit */
	plenum_pendulum pendulum;
	plenum_air air;
	plenum_calibration calibration;
	plenum_prior prior;    /* PLENUM_PRIOR_INIT */
	plenum_provenance provenance;
	/* The unit its lengths are written in: the one most of the lengths of
	 * the file it was read from used (a tie: mm); a new design's are the
	 * built device's, mostly inches (the paper's simulation: mm); a
	 * command's --units sets it. */
	plenum_units units;
	size_t nholes;
	size_t cap;
	plenum_hole *holes;    /* owned; freed by plenum_design_free */
} plenum_design;

/* Fills d with the defaults of the built device (the paper's Appendix V
 * physics, a 9 in sheet with a 4 in x 4 in patch) and no holes. */
void plenum_design_init(plenum_design *d);
/* The paper's simulation: a disc of radius 0.25 m, the same physics. */
void plenum_design_init_paper_simulation(plenum_design *d);
void plenum_design_free(plenum_design *d);
/* Deep copy; out is overwritten (not freed first). */
int plenum_design_copy(plenum_design *out, const plenum_design *src);
int plenum_design_add_hole(plenum_design *d, int id, double x, double y, int drill);
/* Removes every hole, keeping the rest. */
void plenum_design_clear_holes(plenum_design *d);
/* The hole with this id, or NULL. */
const plenum_hole *plenum_design_find_hole(const plenum_design *d, int id);
/* Diameter of a hole (from the drill table), m. */
double plenum_hole_diameter(const plenum_hole *h);
/* The next unused hole id (one more than the largest). */
int plenum_design_next_id(const plenum_design *d);

/* Is the point (x, y) with a circle of radius r wholly inside the region? */
int plenum_region_contains(const plenum_region *reg, double x, double y, double r);
/* Area of the region, m^2. */
double plenum_region_area(const plenum_region *reg);
/* Half extents of the region's bounding box, m. */
void plenum_region_half_extent(const plenum_region *reg, double *hx, double *hy);

/* An upper bound on how many holes of the design's smallest allowed drill
 * fit in its region at its spacing (Thue's circle-packing density), and a
 * count that certainly fits (a hexagonal lattice); either may be NULL. */
void plenum_design_capacity(const plenum_design *d, size_t *upper, size_t *lattice);

/* The plenum pressure (Pa, absolute) the jets see.  For a pressure supply it
 * is air.plenum_pressure; for a flow supply it follows from the orifice
 * equation Q = Cd A_total sqrt(2 dP / rho) over the total open hole area. */
double plenum_design_plenum_pressure(const plenum_design *d);

/* ---- validation ---- */

typedef enum {
	PLENUM_VIOLATION_PARAMETER,      /* a parameter makes no physical sense */
	PLENUM_VIOLATION_DRILL_UNKNOWN,  /* not a known drill (drill.h) */
	PLENUM_VIOLATION_DRILL_RANGE,    /* not among the design's drills */
	PLENUM_VIOLATION_OUTSIDE_SHEET,  /* the hole's circle leaves the sheet */
	PLENUM_VIOLATION_OUTSIDE_REGION, /* the hole's circle leaves the array region */
	PLENUM_VIOLATION_SPACING,        /* two holes closer than min_spacing */
	PLENUM_VIOLATION_DUPLICATE_ID,
	PLENUM_VIOLATION_DRILL_COUNT     /* more distinct drills than max_drills */
} plenum_violation_kind;

typedef struct {
	plenum_violation_kind kind;
	int hole_a;         /* hole id, or 0 */
	int hole_b;         /* second hole id (spacing, duplicate), or 0 */
	double amount;      /* SI: distance short, overhang, ... */
	char message[320];  /* one line, with ids, amounts and a way out */
} plenum_violation;

typedef struct {
	size_t count;
	size_t cap;
	plenum_violation *items;
	size_t dropped; /* further violations found but not stored */
} plenum_violations;
#define PLENUM_VIOLATIONS_INIT {.count = 0, .cap = 0, .items = NULL, .dropped = 0}
#define PLENUM_VIOLATIONS_MAX 10000 /* entries stored; the rest are counted */

/* Checks every rule and appends one entry per violation to out (which the
 * caller frees).  Returns 0 when the checks ran (out->count says whether the
 * design is valid), negative only when memory ran out.  Spacing is checked
 * on a grid, so 100 000 holes take well under a second. */
int plenum_design_validate(const plenum_design *d, plenum_violations *out);
/* The validity gate of everything that makes something from a design (the
 * template, G-code, export): validates d and returns 0 when it keeps every
 * rule.  When it does not, the last error says so in one message (the
 * number of problems, the first three, and how many more
 * plenum_design_validate lists) and PLENUM_EINVALID comes back.  When out is
 * not NULL (and empty, PLENUM_VIOLATIONS_INIT) it receives the violations
 * either way, for a caller that goes on anyway, e.g. to draw a template with
 * its faults in red; the caller frees them.  PLENUM_ENOMEM when memory ran
 * out (out is then empty).
 *
 *     if ((rc = plenum_design_require_valid(d, NULL)) < 0)
 *         return rc;
 */
int plenum_design_require_valid(const plenum_design *d, plenum_violations *out);
void plenum_violations_free(plenum_violations *v);

#ifdef __cplusplus
}
#endif
#endif
