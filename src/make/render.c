/* src/make/render.c: the 1:1 drilling template (include/plenum/render.h): page
 * layout, tiling with seams clear of the array, the drilling order of
 * `plenum gcode` (order.h), and the drawing itself with cairo.  The paper's
 * own template (Appendix II) was in pixels with every hole the same size
 * (DESIGN.md, defect 8); here every length is true. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>
#include <cairo.h>
#include "util/c_locale.h"
#include "plenum/design_io.h"
#include "plenum/drill.h"
#include "plenum/evaluate.h"
#include "plenum/order.h"
#include "plenum/paper.h"
#include "plenum/render.h"
#include "plenum/units.h"
#include "make/render_internal.h"

#define MM 1e-3
#define INCH PLENUM_INCH
#define PT_PER_M (72.0 / 0.0254)

#define MARGIN_MIN (2 * MM)    /* --margin: page edge to anything drawn */
#define MARGIN_MAX (60 * MM)
#define TILE_RULER (15 * MM)   /* the band at the foot of a tile: its cm and in ruler */
#define GAP (4 * MM)           /* between blocks */
#define FRAME (1.5 * MM)       /* around the sheet outline */
#define HEADER (9 * MM)        /* tile label lines at the top of a tile page */
#define OVERLAP_HALF (6 * MM)  /* half the width of an overlap band */
#define KEEP_OUT (0.6 * MM)    /* around a hole's circle, free of other lines */
#define LABEL_GAP (0.7 * MM)   /* circle to its label */
#define DIMS (18 * MM)         /* patch-only: the band holding the edge distances */
#define TB_MAX (120 * MM)      /* widest title block */
#define MAP_W (80 * MM)
#define MAP_H (90 * MM)
#define CANVAS_MAX 10.0        /* m; a larger drawing is refused */
#define TILES_MAX 400

#define FS_NAME (4.2 * MM)
#define FS_TEXT (2.6 * MM)
#define FS_LABEL (2.2 * MM)
#define FS_RULER (2.0 * MM)
#define LEAD 1.4               /* line pitch over font size */

#define W_HOLE (0.12 * MM)
#define W_CROSS (0.08 * MM)
#define W_SHEET (0.3 * MM)
#define W_REGION (0.2 * MM)
#define W_THIN (0.1 * MM)

#define LONG_TICK (3.5 * MM)
#define MARK_ARM (3.5 * MM)
#define MARK_RADIUS (2 * MM)

/* glyph of the axes, relative to its origin (design coordinates, m) */
#define GLYPH_X0 (-1 * MM)
#define GLYPH_X1 (15 * MM)
#define GLYPH_Y0 (-4.5 * MM)
#define GLYPH_Y1 (13 * MM)
#define GLYPH_ARROW (9 * MM)

/* ---- enums ---- */

const char *plenum_template_format_to_string(plenum_template_format f)
{
	return plenum_surface_format_to_string(f);
}

int plenum_template_format_from_string(plenum_template_format *out, const char *s)
{
	if (plenum_surface_format_from_string(out, s) == 0)
		return 0;
	return plenum_error(PLENUM_EINPUT, "unknown template format '%s': use pdf, svg or png",
	                    s ? s : "");
}

int plenum_template_format_from_path(plenum_template_format *out, const char *path)
{
	char ext[16];
	plenum_path_extension(path, ext, sizeof ext);
	if (plenum_template_format_from_string(out, ext) < 0)
		return plenum_error(PLENUM_EINPUT, "cannot tell the format of '%s': name it .pdf, .svg or .png",
		                    path);
	return 0;
}

/* ---- small helpers ---- */

typedef struct {
	double x0, y0, x1, y1; /* x0 <= x1, y0 <= y1 */
} rect;

static rect rect_empty(void)
{
	rect r = {INFINITY, INFINITY, -INFINITY, -INFINITY};
	return r;
}

static void rect_add(rect *r, double x0, double y0, double x1, double y1)
{
	if (x0 < r->x0) r->x0 = x0;
	if (y0 < r->y0) r->y0 = y0;
	if (x1 > r->x1) r->x1 = x1;
	if (y1 > r->y1) r->y1 = y1;
}

static void rect_union(rect *r, rect o)
{
	rect_add(r, o.x0, o.y0, o.x1, o.y1);
}

static rect rect_grow(rect r, double by)
{
	rect g = {r.x0 - by, r.y0 - by, r.x1 + by, r.y1 + by};
	return g;
}

static int rects_meet(rect a, rect b, double pad)
{
	return a.x0 < b.x1 + pad && b.x0 < a.x1 + pad && a.y0 < b.y1 + pad && b.y0 < a.y1 + pad;
}

/* Distance from (x, y) to the rectangle (0 inside). */
static double rect_distance(rect r, double x, double y)
{
	double dx = x < r.x0 ? r.x0 - x : x > r.x1 ? x - r.x1 : 0;
	double dy = y < r.y0 ? r.y0 - y : y > r.y1 ? y - r.y1 : 0;
	return hypot(dx, dy);
}

/* printf in the C locale. */
static void fmt(char *buf, size_t n, const char *f, ...) __attribute__((format(printf, 3, 4)));
static void fmt(char *buf, size_t n, const char *f, ...)
{
	va_list ap;
	va_start(ap, f);
	locale_t old = plenum_c_locale_push();
	vsnprintf(buf, n, f, ap);
	plenum_c_locale_pop(old);
	va_end(ap);
}

static void set_font(cairo_t *cr, double size, int bold)
{
	cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
	                       bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, size);
}

static double text_width(cairo_t *cr, const char *s, double size, int bold)
{
	cairo_text_extents_t e;
	set_font(cr, size, bold);
	cairo_text_extents(cr, s, &e);
	return e.x_advance;
}

/* ---- the layout ---- */

typedef struct {
	char text[200];
	double size;
	int bold, red;
} title_line;

typedef struct {
	int drill;
	size_t count;
	char numbers[64]; /* drilling numbers, as ranges */
	int bad;          /* not a number drill */
} legend_row;

typedef struct {
	size_t page;
	double x, y;         /* page, top-left */
	size_t first, count; /* legend rows */
} legend_part;

typedef struct {
	double lo, hi;
} span;

typedef struct {
	plenum_template_plan plan;
	const plenum_design *d;
	plenum_template_options o;
	cairo_surface_t *ms;   /* measuring */
	cairo_t *m;
	double digit_h;        /* ink height of digits over the font size */
	int text_paths;        /* draw text as outlines (SVG) */

	/* holes */
	double *r;             /* m, radius (0 for an unknown drill) */
	unsigned char *bad;    /* drawn in red */
	rect *lab;             /* label boxes, design coordinates; baseline at y0 */
	char (*num_text)[16];
	char (*drill_text)[16];
	double *num_w;         /* width of the bold number */
	size_t (*pairs)[2];    /* holes too close to each other (indices) */
	size_t npairs;
	size_t nviolations;

	/* the drawing */
	int patch;
	rect core;             /* the sheet (or the array) with every hole and label */
	rect canvas;           /* everything the sheet drawing puts on paper */
	double gx, gy;         /* origin of the axes glyph, design coordinates */

	/* tiles */
	double *xs, *ys;       /* seams, ascending */
	size_t nxs, nys;
	double tile_w, tile_h; /* page size of the tiles */

	/* the key */
	title_line title[14];
	size_t ntitle;
	double tb_h;
	legend_row *rows;
	size_t nrows;
	double lcol[5], l_w, l_row, l_head;
	double rh_w, rh_h;     /* one horizontal ruler block */
	double rx_w, rx_h;     /* the two horizontal rulers */
	double ry_w, ry_h;     /* one vertical ruler block */
	int have_title;
	size_t title_page;
	double title_x, title_y;
	legend_part *lp;
	size_t nlp, caplp;
	int have_map;
	size_t map_page;
	double map_x, map_y;

	char date[32];         /* for the title block, "" when none */
	char iso_date[40];     /* for cairo */
	char pdf_date[40];     /* "D:..." */
	char paper_name[64];
} layout;

static void layout_free(layout *L)
{
	plenum_template_plan_free(&L->plan);
	if (L->m)
		cairo_destroy(L->m);
	if (L->ms)
		cairo_surface_destroy(L->ms);
	free(L->r);
	free(L->bad);
	free(L->lab);
	free(L->num_text);
	free(L->drill_text);
	free(L->num_w);
	free(L->pairs);
	free(L->xs);
	free(L->ys);
	free(L->rows);
	free(L->lp);
	memset(L, 0, sizeof *L);
}

void plenum_template_plan_free(plenum_template_plan *p)
{
	free(p->pages);
	free(p->rulers);
	free(p->marks);
	free(p->hole_page);
	free(p->hole_number);
	plenum_template_plan e = PLENUM_TEMPLATE_PLAN_INIT;
	*p = e;
}

static int oom(void)
{
	return plenum_error(PLENUM_ENOMEM, "out of memory laying out the template");
}

static int add_page(layout *L, plenum_page_kind kind, double w, double h, size_t *index)
{
	plenum_template_plan *p = &L->plan;
	plenum_template_page *n = realloc(p->pages, (p->npages + 1) * sizeof *n);
	if (!n)
		return oom();
	p->pages = n;
	plenum_template_page pg = {kind, w, h, 0, 0, 0, 0, 0, 0, -1, -1};
	n[p->npages] = pg;
	if (index)
		*index = p->npages;
	p->npages++;
	return 0;
}

static int add_ruler(layout *L, size_t page, double x, double y, int vertical, double length)
{
	plenum_template_plan *p = &L->plan;
	plenum_template_ruler *n = realloc(p->rulers, (p->nrulers + 1) * sizeof *n);
	if (!n)
		return oom();
	p->rulers = n;
	plenum_template_ruler r;
	r.page = page;
	r.x = x;
	r.y = y;
	r.dx = vertical ? 0 : 1;
	r.dy = vertical ? -1 : 0;
	r.nx = vertical ? 1 : 0;
	r.ny = vertical ? 0 : -1;
	r.length = length;
	r.major = length > 0.1 ? INCH : 10 * MM;
	r.long_tick = LONG_TICK;
	n[p->nrulers++] = r;
	return 0;
}

static int add_legend_part(layout *L, size_t page, double x, double y, size_t first, size_t count)
{
	if (L->nlp == L->caplp) {
		size_t cap = L->caplp ? 2 * L->caplp : 8;
		legend_part *n = realloc(L->lp, cap * sizeof *n);
		if (!n)
			return oom();
		L->lp = n;
		L->caplp = cap;
	}
	legend_part part = {page, x, y, first, count};
	L->lp[L->nlp++] = part;
	return 0;
}

/* ---- drilling order ---- */

/* number[i] = place of hole i (from 1) in the order `plenum gcode` drills
 * it from its default origin, the sheet centre; a design gcode refuses (an
 * invalid one drawn with --force) is numbered by the same routine. */
int plenum_template_hole_numbers(int *number, const plenum_design *d)
{
	if (d->nholes == 0)
		return 0;
	size_t *order = malloc(d->nholes * sizeof *order);
	if (!order)
		return oom();
	int rc = plenum_order_holes(order, d, 0.0, 0.0);
	if (rc == 0)
		for (size_t k = 0; k < d->nholes; k++)
			number[order[k]] = (int)k + 1;
	free(order);
	return rc;
}

/* ---- holes, labels and the sheet drawing ---- */

static size_t hole_index(const plenum_design *d, int id)
{
	const plenum_hole *h = plenum_design_find_hole(d, id);
	return h ? (size_t)(h - d->holes) : (size_t)-1;
}

static int check_design(layout *L)
{
	const plenum_design *d = L->d;
	plenum_violations v = PLENUM_VIOLATIONS_INIT;
	int rc = plenum_design_validate(d, &v);
	if (rc < 0)
		goto done;
	L->nviolations = v.count + v.dropped;
	if (L->nviolations && !L->o.force) {
		if (L->nviolations == 1)
			rc = plenum_error(PLENUM_EINVALID, "design '%s' is invalid: %s", d->name,
			                  v.items[0].message);
		else
			rc = plenum_error(PLENUM_EINVALID,
			                  "design '%s' is invalid: %s (and %zu more problems; "
			                  "`plenum check` lists them)",
			                  d->name, v.count ? v.items[0].message : "", L->nviolations - 1);
		goto done;
	}
	for (size_t k = 0; k < v.count; k++) {
		const plenum_violation *e = &v.items[k];
		size_t a = e->hole_a ? hole_index(d, e->hole_a) : (size_t)-1;
		size_t b = e->hole_b ? hole_index(d, e->hole_b) : (size_t)-1;
		if (a != (size_t)-1)
			L->bad[a] = 1;
		if (b != (size_t)-1)
			L->bad[b] = 1;
		if (e->kind == PLENUM_VIOLATION_SPACING && a != (size_t)-1 && b != (size_t)-1) {
			size_t (*n)[2] = realloc(L->pairs, (L->npairs + 1) * sizeof *n);
			if (!n) {
				rc = oom();
				goto done;
			}
			L->pairs = n;
			n[L->npairs][0] = a;
			n[L->npairs][1] = b;
			L->npairs++;
		}
	}
	rc = 0;
done:
	plenum_violations_free(&v);
	return rc;
}

/* The box of a label w x h placed beyond a circle of radius r at (x, y)
 * in direction (ux, uy), its nearest corner or edge r + LABEL_GAP away. */
static rect label_box(double x, double y, double r, double ux, double uy, double w, double h)
{
	double cx = x + (r + LABEL_GAP) * ux + (ux > 1e-9 ? w / 2 : ux < -1e-9 ? -w / 2 : 0);
	double cy = y + (r + LABEL_GAP) * uy + (uy > 1e-9 ? h / 2 : uy < -1e-9 ? -h / 2 : 0);
	rect b = {cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2};
	return b;
}

typedef struct {
	double x;
	size_t i;
} keyed;

static int cmp_keyed(const void *a, const void *b)
{
	const keyed *x = a, *y = b;
	if (x->x != y->x)
		return x->x < y->x ? -1 : 1;
	return (x->i > y->i) - (x->i < y->i);
}

/* Places each hole's label "N #D" beside it where it meets no other hole
 * and no label placed before; neighbours are found through the holes
 * sorted by x. */
static int place_labels(layout *L)
{
	const plenum_design *d = L->d;
	size_t n = d->nholes;
	int rc = 0;
	keyed *by_x = malloc((n ? n : 1) * sizeof *by_x);
	unsigned char *placed = calloc(n ? n : 1, 1);
	if (!by_x || !placed) {
		rc = oom();
		goto done;
	}
	double rmax = 0, wmax = 0;
	double h = L->digit_h * FS_LABEL;
	for (size_t i = 0; i < n; i++) {
		by_x[i].x = d->holes[i].x;
		by_x[i].i = i;
		if (L->r[i] > rmax)
			rmax = L->r[i];
		double w = L->num_w[i] + text_width(L->m, L->drill_text[i], FS_LABEL, 0);
		L->lab[i].x1 = w; /* width for now */
		if (w > wmax)
			wmax = w;
	}
	qsort(by_x, n, sizeof *by_x, cmp_keyed);
	double reach = 2 * rmax + LABEL_GAP + 2 * wmax + KEEP_OUT + 1 * MM;
	static const double dirs[8][2] = {
		{0.70710678118654752, 0.70710678118654752}, {-0.70710678118654752, 0.70710678118654752},
		{0.70710678118654752, -0.70710678118654752}, {-0.70710678118654752, -0.70710678118654752},
		{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
	for (size_t i = 0; i < n; i++) {
		const plenum_hole *hi = &d->holes[i];
		double w = L->lab[i].x1;
		/* the neighbours: holes with |x - xi| < reach */
		size_t lo = 0, hi_ = n;
		while (lo < hi_) {
			size_t mid = (lo + hi_) / 2;
			if (by_x[mid].x < hi->x - reach)
				lo = mid + 1;
			else
				hi_ = mid;
		}
		rect best = label_box(hi->x, hi->y, L->r[i], dirs[0][0], dirs[0][1], w, h);
		for (int k = 0; k < 8; k++) {
			rect b = label_box(hi->x, hi->y, L->r[i], dirs[k][0], dirs[k][1], w, h);
			int clash = 0;
			for (size_t s = lo; s < n && by_x[s].x <= hi->x + reach && !clash; s++) {
				size_t j = by_x[s].i;
				if (j == i)
					continue;
				const plenum_hole *hj = &d->holes[j];
				if (rect_distance(b, hj->x, hj->y) < L->r[j] + KEEP_OUT + 0.2 * MM)
					clash = 1;
				else if (placed[j] && rects_meet(b, L->lab[j], 0.3 * MM))
					clash = 1;
			}
			if (!clash) {
				best = b;
				break;
			}
		}
		L->lab[i] = best;
		placed[i] = 1;
	}
done:
	free(by_x);
	free(placed);
	return rc;
}

static int glyph_clear(const layout *L, double ox, double oy, rect avoid)
{
	rect g = {ox + GLYPH_X0, oy + GLYPH_Y0, ox + GLYPH_X1, oy + GLYPH_Y1};
	if (rects_meet(g, avoid, 2 * MM))
		return 0;
	for (size_t i = 0; i < L->d->nholes; i++) {
		const plenum_hole *h = &L->d->holes[i];
		if (rect_distance(g, h->x, h->y) < L->r[i] + KEEP_OUT + 1 * MM ||
		    rects_meet(g, L->lab[i], 1 * MM))
			return 0;
	}
	return 1;
}

/* The parts of the drawing: core (what holds holes), canvas (all of it),
 * and where the axes glyph goes. */
static void frame_drawing(layout *L)
{
	const plenum_design *d = L->d;
	double hx, hy;
	plenum_region_half_extent(&d->region, &hx, &hy);
	rect region = {-hx, -hy, hx, hy};
	rect holes = rect_empty();
	for (size_t i = 0; i < d->nholes; i++) {
		const plenum_hole *h = &d->holes[i];
		double k = L->r[i] + KEEP_OUT;
		rect_add(&holes, h->x - k, h->y - k, h->x + k, h->y + k);
		rect_union(&holes, L->lab[i]);
	}
	if (L->patch) {
		L->core = region;
		rect_union(&L->core, holes);
		L->canvas = rect_grow(L->core, DIMS);
		L->gx = L->canvas.x0 - GLYPH_X0 + 1 * MM;
		L->gy = L->canvas.y0 - GLYPH_Y0 + 1 * MM;
		return;
	}
	double sx = d->sheet.width / 2, sy = d->sheet.height / 2;
	rect sheet = {-sx, -sy, sx, sy};
	L->core = sheet;
	rect_union(&L->core, holes);
	L->canvas = rect_grow(L->core, FRAME);
	rect inner = region;
	rect_union(&inner, holes);
	/* inside the sheet's lower-left corner if that is clear, else below it */
	double ox = -sx + 3 * MM - GLYPH_X0, oy = -sy + 3 * MM - GLYPH_Y0;
	if (glyph_clear(L, ox, oy, inner)) {
		L->gx = ox;
		L->gy = oy;
		return;
	}
	L->gx = L->canvas.x0 - GLYPH_X0;
	L->gy = L->canvas.y0 - 2 * MM - GLYPH_Y1;
	rect_add(&L->canvas, L->gx + GLYPH_X0, L->gy + GLYPH_Y0, L->gx + GLYPH_X1, L->gy + GLYPH_Y1);
}

/* ---- the key: title block, legend, rulers ---- */

static void fit_line(layout *L, title_line *t)
{
	double w = text_width(L->m, t->text, t->size, t->bold);
	if (w > TB_MAX) {
		double s = t->size * TB_MAX / w;
		t->size = s > 0.6 * t->size ? s : 0.6 * t->size;
	}
	size_t n = strlen(t->text);
	while (n > 4 && text_width(L->m, t->text, t->size, t->bold) > TB_MAX) {
		/* cut at a character boundary of UTF-8 */
		n--;
		while (n > 0 && ((unsigned char)t->text[n] & 0xC0) == 0x80)
			n--;
		memcpy(t->text + n, "...", 4);
	}
}

int plenum_template_valve_line(char *buf, size_t size, const plenum_design *d, double pressure)
{
	if (d->air.supply != PLENUM_SUPPLY_FLOW) {
		double p = plenum_design_max_pressure(d);
		snprintf(buf, size, "regulated at %.0f Pa (%.1f mmH2O) above ambient", p, p / 9.80665);
		return 0;
	}
	double p = pressure, pmax = plenum_design_max_pressure(d);
	const char *how = "as given";
	if (p < 0) {
		plenum_eval_result r;
		int rc = plenum_evaluate(&r, d, NULL);
		if (rc < 0)
			return rc;
		p = r.recommended_pressure;
		how = "recommended";
	}
	snprintf(buf, size, "%.0f Pa (%.1f mmH2O) above ambient, %s; open %.0f Pa", p, p / 9.80665,
	         how, pmax);
	return 0;
}

static void add_title(layout *L, double size, int bold, int red, const char *text)
{
	if (L->ntitle >= sizeof L->title / sizeof L->title[0])
		return;
	title_line *t = &L->title[L->ntitle++];
	snprintf(t->text, sizeof t->text, "%s", text);
	t->size = size;
	t->bold = bold;
	t->red = red;
	fit_line(L, t);
}

static void title_lines(layout *L, const char *pages_line)
{
	const plenum_design *d = L->d;
	char b[200];
	L->ntitle = 0;
	fmt(b, sizeof b, "%s: drilling template at 1:1", d->name[0] ? d->name : "design");
	add_title(L, FS_NAME, 1, 0, b);
	int small = 0, large = 0;
	for (size_t i = 0; i < L->nrows; i++) {
		if (L->rows[i].bad)
			continue;
		double dia = plenum_drill_diameter(L->rows[i].drill);
		if (!small || dia < plenum_drill_diameter(small))
			small = L->rows[i].drill;
		if (!large || dia > plenum_drill_diameter(large))
			large = L->rows[i].drill;
	}
	char sn[PLENUM_DRILL_NAME_MAX], ln[PLENUM_DRILL_NAME_MAX];
	if (small)
		fmt(b, sizeof b, "%zu hole%s with %zu drill%s (%s to %s), centres at least %.2f mm (%.3f in) apart",
		    d->nholes, d->nholes == 1 ? "" : "s", L->nrows, L->nrows == 1 ? "" : "s",
		    plenum_drill_name(sn, sizeof sn, small), plenum_drill_name(ln, sizeof ln, large),
		    d->min_spacing / MM, d->min_spacing / INCH);
	else
		fmt(b, sizeof b, "%zu holes, centres at least %.2f mm (%.3f in) apart", d->nholes,
		    d->min_spacing / MM, d->min_spacing / INCH);
	add_title(L, FS_TEXT, 0, 0, b);
	fmt(b, sizeof b, "Sheet %.2f x %.2f mm (%.3f x %.3f in)%s%s, %.3f mm thick",
	    d->sheet.width / MM, d->sheet.height / MM, d->sheet.width / INCH, d->sheet.height / INCH,
	    d->sheet.material[0] ? ", " : "", d->sheet.material, d->sheet.thickness / MM);
	add_title(L, FS_TEXT, 0, 0, b);
	if (d->region.shape == PLENUM_REGION_DISC)
		fmt(b, sizeof b, "Array: a disc of radius %.2f mm (%.3f in) at the sheet centre",
		    d->region.radius / MM, d->region.radius / INCH);
	else
		fmt(b, sizeof b, "Array %.2f x %.2f mm (%.3f x %.3f in) at the sheet centre",
		    d->region.width / MM, d->region.height / MM, d->region.width / INCH,
		    d->region.height / INCH);
	add_title(L, FS_TEXT, 0, 0, b);
	const plenum_provenance *p = &d->provenance;
	if (p->present && (isfinite(p->j_held_out) || isfinite(p->j_in_sample))) {
		char j[120] = "", rest[120] = "";
		if (isfinite(p->j_held_out) && isfinite(p->j_in_sample))
			fmt(j, sizeof j, "J %.4f held out, %.4f in the search", p->j_held_out, p->j_in_sample);
		else if (isfinite(p->j_held_out))
			fmt(j, sizeof j, "J %.4f held out", p->j_held_out);
		else
			fmt(j, sizeof j, "J %.4f in the search", p->j_in_sample);
		if (p->algorithm[0])
			fmt(rest, sizeof rest, " (%s, seed %llu)", p->algorithm, (unsigned long long)p->seed);
		fmt(b, sizeof b, "%s%s", j, rest);
		add_title(L, FS_TEXT, 0, 0, b);
	}
	/* The recommended valve setting, when the caller has one: it follows
	 * from the physics of the operating point, which the template leaves
	 * to its caller. */
	if (L->o.valve_setting && L->o.valve_setting[0]) {
		fmt(b, sizeof b, "Valve: %s", L->o.valve_setting);
		add_title(L, FS_TEXT, 1, 0, b);
	}
	fmt(b, sizeof b, "Date %s    plenum %s", L->date[0] ? L->date : "not recorded", PLENUM_VERSION);
	add_title(L, FS_TEXT, 0, 0, b);
	if (pages_line)
		add_title(L, FS_TEXT, 0, 0, pages_line);
	add_title(L, FS_TEXT, 1, 0, "Print at 100 % (Actual size). Measure both rulers before drilling.");
	add_title(L, FS_TEXT, 0, 0, "Seen from the drilled (top) side: +x right, +y away from you.");
	add_title(L, FS_TEXT, 0, 0, "Centre-punch every cross; the hole numbers give the drilling order.");
	add_title(L, FS_TEXT, 0, 0, "Clamp the sheet on a scrap backing board so the drills exit clean.");
	if (L->nviolations) {
		fmt(b, sizeof b, "INVALID DESIGN, drawn with --force: %zu problem%s, marked in red",
		    L->nviolations, L->nviolations == 1 ? "" : "s");
		add_title(L, FS_TEXT, 1, 1, b);
	}
	L->tb_h = 0;
	for (size_t i = 0; i < L->ntitle; i++)
		L->tb_h += L->title[i].size * LEAD;
}

static void ranges(char *buf, size_t n, const int *nums, size_t count)
{
	size_t len = 0;
	buf[0] = '\0';
	for (size_t k = 0; k < count;) {
		size_t e = k;
		while (e + 1 < count && nums[e + 1] == nums[e] + 1)
			e++;
		char part[32];
		if (e == k)
			snprintf(part, sizeof part, "%s%d", len ? ", " : "", nums[k]);
		else
			snprintf(part, sizeof part, "%s%d-%d", len ? ", " : "", nums[k], nums[e]);
		if (len + strlen(part) + 4 >= n) {
			snprintf(buf + len, n - len, ", ...");
			return;
		}
		memcpy(buf + len, part, strlen(part) + 1);
		len += strlen(part);
		k = e + 1;
	}
}

static int cmp_int(const void *a, const void *b)
{
	int x = *(const int *)a, y = *(const int *)b;
	return (x > y) - (x < y);
}

static int legend_rows(layout *L)
{
	const plenum_design *d = L->d;
	const int *number = L->plan.hole_number;
	int *nums = malloc((d->nholes ? d->nholes : 1) * sizeof *nums);
	int *first = malloc((d->nholes ? d->nholes : 1) * sizeof *first);
	L->rows = calloc(d->nholes ? d->nholes : 1, sizeof *L->rows);
	if (!nums || !first || !L->rows) {
		free(nums);
		free(first);
		return oom();
	}
	/* one row per drill, in the order the drills are first used */
	for (size_t i = 0; i < d->nholes; i++) {
		size_t k = 0;
		while (k < L->nrows && L->rows[k].drill != d->holes[i].drill)
			k++;
		if (k == L->nrows) {
			L->rows[k].drill = d->holes[i].drill;
			L->rows[k].bad = plenum_drill_diameter(d->holes[i].drill) <= 0;
			first[k] = number[i];
			L->nrows++;
		}
		L->rows[k].count++;
		if (number[i] < first[k])
			first[k] = number[i];
	}
	/* sort rows by their first drilling number */
	for (size_t a = 1; a < L->nrows; a++)
		for (size_t b = a; b > 0 && first[b] < first[b - 1]; b--) {
			legend_row t = L->rows[b];
			L->rows[b] = L->rows[b - 1];
			L->rows[b - 1] = t;
			int f = first[b];
			first[b] = first[b - 1];
			first[b - 1] = f;
		}
	for (size_t k = 0; k < L->nrows; k++) {
		size_t c = 0;
		for (size_t i = 0; i < d->nholes; i++)
			if (d->holes[i].drill == L->rows[k].drill)
				nums[c++] = number[i];
		qsort(nums, c, sizeof *nums, cmp_int);
		ranges(L->rows[k].numbers, sizeof L->rows[k].numbers, nums, c);
	}
	free(nums);
	free(first);

	static const char *const heads[5] = {"Drill", "in", "mm", "Holes", "Numbers"};
	for (int c = 0; c < 5; c++)
		L->lcol[c] = text_width(L->m, heads[c], FS_TEXT, 1);
	for (size_t k = 0; k < L->nrows; k++) {
		char cell[5][72];
		double in = plenum_drill_inches(L->rows[k].drill);
		plenum_drill_name(cell[0], sizeof cell[0], L->rows[k].drill);
		fmt(cell[1], sizeof cell[1], "%.4f", in);
		fmt(cell[2], sizeof cell[2], "%.3f", in * 25.4);
		fmt(cell[3], sizeof cell[3], "%zu", L->rows[k].count);
		fmt(cell[4], sizeof cell[4], "%s", L->rows[k].numbers);
		for (int c = 0; c < 5; c++) {
			double w = text_width(L->m, cell[c], FS_TEXT, 0);
			if (w > L->lcol[c])
				L->lcol[c] = w;
		}
	}
	L->l_w = 0;
	for (int c = 0; c < 5; c++) {
		L->lcol[c] += 3 * MM;
		L->l_w += L->lcol[c];
	}
	double heading = text_width(L->m, "Drills, in drilling order", FS_TEXT, 1);
	if (heading > L->l_w)
		L->l_w = heading;
	L->l_row = FS_TEXT * LEAD;
	L->l_head = 2 * L->l_row;
	return 0;
}

static size_t legend_count(const layout *L)
{
	return L->nrows ? L->nrows : 1; /* "no holes" takes a row */
}

/* Columns needed to hold the legend in w x h, or 0 when it does not fit. */
static size_t legend_cols(const layout *L, double w, double h)
{
	if (h < L->l_head + L->l_row || w < L->l_w)
		return 0;
	size_t per = (size_t)((h - L->l_head) / L->l_row);
	size_t cols = (legend_count(L) + per - 1) / per;
	if (cols * L->l_w + (cols - 1) * GAP > w)
		return 0;
	return cols;
}

static double legend_height(const layout *L, size_t cols)
{
	size_t per = (legend_count(L) + cols - 1) / cols;
	return L->l_head + (double)per * L->l_row;
}

static int place_legend(layout *L, size_t page, double x, double y, size_t cols)
{
	size_t n = legend_count(L), per = (n + cols - 1) / cols;
	for (size_t c = 0, first = 0; first < n; c++, first += per) {
		size_t count = n - first < per ? n - first : per;
		int rc = add_legend_part(L, page, x + (double)c * (L->l_w + GAP), y, first, count);
		if (rc < 0)
			return rc;
	}
	return 0;
}

static void ruler_sizes(layout *L)
{
	double half0 = text_width(L->m, "0", FS_RULER, 0) / 2 + 0.3 * MM;
	double cap = text_width(L->m, "100 mm", FS_RULER, 1);
	double cap_in = text_width(L->m, "4 in", FS_RULER, 1);
	if (cap_in > cap)
		cap = cap_in;
	L->rh_h = L->digit_h * FS_RULER + 0.8 * MM + LONG_TICK + 0.3 * MM;
	L->rh_w = half0 + 4 * INCH + half0 + 2 * MM + cap;
	L->rx_w = L->rh_w;
	L->rx_h = 2 * L->rh_h + 3 * MM;
	double lab = LONG_TICK + 0.8 * MM + text_width(L->m, "100", FS_RULER, 0);
	L->ry_w = lab > cap ? lab : cap;
	L->ry_h = 1 * MM + 4 * INCH + 1 * MM + 3.6 * MM;
}

/* The two horizontal rulers with their top-left corner at (x, y). */
static int place_x_rulers(layout *L, size_t page, double x, double y)
{
	double half0 = text_width(L->m, "0", FS_RULER, 0) / 2 + 0.3 * MM;
	int rc = add_ruler(L, page, x + half0, y + L->rh_h - 0.15 * MM, 0, 100 * MM);
	if (rc >= 0)
		rc = add_ruler(L, page, x + half0, y + L->rh_h + 3 * MM + L->rh_h - 0.15 * MM, 0, 4 * INCH);
	return rc;
}

/* One vertical ruler with its block's top-left corner at (x, y). */
static int place_y_ruler(layout *L, size_t page, double x, double y, double length)
{
	return add_ruler(L, page, x, y + 1 * MM + 4 * INCH, 1, length);
}

/* The ruler at the foot of every tile, so that a reprinted tile can be
 * checked on its own: 10 cm with its ticks up and 4 in with its ticks
 * down, on one baseline. */
static int tile_rulers(layout *L, size_t page)
{
	const plenum_template_page *pg = &L->plan.pages[page];
	double half0 = text_width(L->m, "0", FS_RULER, 0) / 2 + 0.3 * MM;
	double x = L->o.margin + half0, y = pg->height - L->o.margin - TILE_RULER / 2;
	int rc = add_ruler(L, page, x, y, 0, 100 * MM);
	if (rc >= 0)
		rc = add_ruler(L, page, x, y, 0, 4 * INCH);
	if (rc >= 0)
		L->plan.rulers[L->plan.nrulers - 1].ny = 1;
	return rc;
}

/* ---- page arrangements ---- */

typedef struct {
	double x0, y0, x1, y1; /* page coordinates */
} band;

static double bw(band b) { return b.x1 - b.x0; }
static double bh(band b) { return b.y1 - b.y0; }

/* Lays the drawing and the whole key out on one page W x H with the
 * drawing centred.  Returns 1 (and commits when commit) if it fits, 0 if
 * not, negative on error. */
static int try_single(layout *L, double W, double H, plenum_page_kind kind, int commit,
                      int with_key)
{
	rect C = L->canvas;
	double cl = W / 2 + C.x0, cr = W / 2 + C.x1, ct = H / 2 - C.y1, cb = H / 2 - C.y0;
	if (cl < L->o.margin || cr > W - L->o.margin || ct < L->o.margin || cb > H - L->o.margin)
		return 0;
	if (!with_key) {
		if (!commit)
			return 1;
		size_t pg;
		int rc = add_page(L, kind, W, H, &pg);
		if (rc < 0)
			return rc;
		L->plan.pages[pg].origin_x = W / 2;
		L->plan.pages[pg].origin_y = H / 2;
		return 1;
	}
	band top = {L->o.margin, L->o.margin, W - L->o.margin, ct - GAP};
	band bottom = {L->o.margin, cb + GAP, W - L->o.margin, H - L->o.margin};
	band left = {L->o.margin, ct, cl - GAP, cb};
	band right = {cr + GAP, ct, W - L->o.margin, cb};

	for (int ys = 0; ys < 3; ys++) {
		/* the vertical rulers: both left, one each side, or beside the legend */
		if (ys == 0 && !(bw(left) >= 2 * L->ry_w + GAP && bh(left) >= L->ry_h))
			continue;
		if (ys == 1 && !(bw(left) >= L->ry_w && bw(right) >= L->ry_w && bh(left) >= L->ry_h))
			continue;
		for (int arr = 0; arr < 3; arr++) {
			/* arr 0: title and x rulers on top, legend below;
			 * arr 1: title on top, x rulers then the legend below;
			 * arr 2: title and legend on top, x rulers below */
			band leg;
			double ty_need, tx_x = 0, tx_y = 0;
			int rx_top = 0;
			if (arr == 0) {
				if (bw(top) < TB_MAX + GAP + L->rx_w)
					continue;
				ty_need = L->tb_h > L->rx_h ? L->tb_h : L->rx_h;
				if (bh(top) < ty_need)
					continue;
				rx_top = 1;
				tx_x = top.x1 - L->rx_w;
				tx_y = top.y0;
				leg = bottom;
			} else if (arr == 1) {
				if (bh(top) < L->tb_h || bw(top) < TB_MAX || bw(bottom) < L->rx_w ||
				    bh(bottom) < L->rx_h)
					continue;
				tx_x = bottom.x0;
				tx_y = bottom.y0;
				leg = bottom;
				leg.y0 += L->rx_h + GAP;
			} else {
				if (bh(top) < L->tb_h || bw(top) < TB_MAX + GAP || bw(bottom) < L->rx_w ||
				    bh(bottom) < L->rx_h)
					continue;
				tx_x = bottom.x0;
				tx_y = bottom.y0;
				leg = top;
				leg.x0 += TB_MAX + GAP;
			}
			(void)rx_top;
			double ry_x = 0, ry_y = 0;
			if (ys == 2) {
				/* the vertical rulers at the right end of the legend's band */
				if (bh(leg) < L->ry_h)
					continue;
				ry_x = leg.x1 - 2 * L->ry_w - GAP;
				ry_y = leg.y0;
				leg.x1 = ry_x - GAP;
			}
			size_t cols = legend_cols(L, bw(leg), bh(leg));
			if (!cols)
				continue;
			if (!commit)
				return 1;
			size_t pg;
			int rc = add_page(L, kind, W, H, &pg);
			if (rc < 0)
				return rc;
			L->plan.pages[pg].origin_x = W / 2;
			L->plan.pages[pg].origin_y = H / 2;
			L->have_title = 1;
			L->title_page = pg;
			L->title_x = top.x0;
			L->title_y = top.y0;
			if ((rc = place_x_rulers(L, pg, tx_x, tx_y)) < 0 ||
			    (rc = place_legend(L, pg, leg.x0, leg.y0, cols)) < 0)
				return rc;
			if (ys == 0) {
				double y = left.y0 + (bh(left) - L->ry_h) / 2;
				rc = place_y_ruler(L, pg, left.x1 - 2 * L->ry_w - GAP, y, 100 * MM);
				if (rc >= 0)
					rc = place_y_ruler(L, pg, left.x1 - L->ry_w, y, 4 * INCH);
			} else if (ys == 1) {
				double y = left.y0 + (bh(left) - L->ry_h) / 2;
				rc = place_y_ruler(L, pg, left.x1 - L->ry_w, y, 100 * MM);
				if (rc >= 0)
					rc = place_y_ruler(L, pg, right.x0, y, 4 * INCH);
			} else {
				rc = place_y_ruler(L, pg, ry_x, ry_y, 100 * MM);
				if (rc >= 0)
					rc = place_y_ruler(L, pg, ry_x + L->ry_w + GAP, ry_y, 4 * INCH);
			}
			return rc < 0 ? rc : 1;
		}
	}
	return 0;
}

/* The smallest page (rounded up to whole mm) that holds the drawing and
 * its key on one page, for SVG and PNG when the paper does not. */
static int compact_page(layout *L, plenum_page_kind kind)
{
	rect C = L->canvas;
	double cw = 2 * fmax(-C.x0, C.x1), ch = 2 * fmax(-C.y0, C.y1);
	double W = fmax(cw + 2 * (L->o.margin + GAP + L->ry_w), TB_MAX + GAP + L->rx_w + 2 * L->o.margin);
	size_t cols = (size_t)((W - 2 * L->o.margin + GAP) / (L->l_w + GAP));
	if (cols < 1)
		cols = 1;
	double top = fmax(L->tb_h, L->rx_h), bottom = legend_height(L, cols);
	if (ch < L->ry_h) {
		W += 2 * (L->ry_w + GAP);
		bottom = fmax(bottom, L->ry_h);
	}
	double H = ch + 2 * (GAP + L->o.margin + fmax(top, bottom));
	W = ceil(W / MM + 1) * MM;
	H = ceil(H / MM + 1) * MM;
	for (int k = 0; k < 40; k++) {
		int rc = try_single(L, W, H, kind, 1, 1);
		if (rc != 0)
			return rc < 0 ? rc : 0;
		W += 5 * MM;
		H += 5 * MM;
	}
	return plenum_error(PLENUM_EINPUT, "the template does not fit on any page");
}

/* Seams cutting [a, b] into tiles at most len long; tile k spans
 * [s_k - o, s_{k+1} + o] (the ends without overlap) and no band
 * [s - o, s + o] meets a forbidden span (f sorted by lo, disjoint).
 * Greedy: each tile as long as it may be, which gives the fewest tiles.
 * Returns the number of seams, or -1 when it cannot be done. */
static long seams_greedy(double a, double b, double len, double o, const span *f, size_t nf,
                         double *out, size_t max)
{
	size_t n = 0;
	double start = a;
	while (b - start > len) {
		/* the band's right edge e moves left, from span start to span
		 * start, until the band [e - 2o, e] meets no span */
		double e = start + len;
		for (;;) {
			size_t lo = 0, hi = nf;
			while (lo < hi) {
				size_t mid = (lo + hi) / 2;
				if (f[mid].lo < e)
					lo = mid + 1;
				else
					hi = mid;
			}
			if (lo == 0 || f[lo - 1].hi <= e - 2 * o)
				break;
			e = f[lo - 1].lo;
		}
		double s = e - o;
		if (s - o <= start + 2 * o || n == max)
			return -1;
		if (out)
			out[n] = s;
		n++;
		start = s - o;
	}
	return (long)n;
}

static int band_free(const span *f, size_t nf, double s, double o)
{
	size_t lo = 0, hi = nf;
	while (lo < hi) {
		size_t mid = (lo + hi) / 2;
		if (f[mid].lo < s + o)
			lo = mid + 1;
		else
			hi = mid;
	}
	return lo == 0 || f[lo - 1].hi <= s - o;
}

/* The same number of seams as the greedy cut, each moved as near as it may
 * go to an even division, so that no tile is a sliver. */
static long seams_1d(double a, double b, double len, double o, const span *f, size_t nf,
                     double *out, size_t max)
{
	long n = seams_greedy(a, b, len, o, f, nf, out, max);
	if (n <= 0)
		return n;
	double start = a, step = 0.5e-3;
	for (long k = 0; k < n; k++) {
		double ideal = a + (b - a) * (double)(k + 1) / (double)(n + 1);
		double hi = start + len - o, lo = start + 3 * o;
		int found = 0;
		for (double d = 0; !found && d <= len; d += step) {
			for (int sgn = 1; sgn >= -1 && !found; sgn -= 2) {
				double s = ideal + sgn * d;
				if ((d == 0 && sgn < 0) || s < lo || s > hi || !band_free(f, nf, s, o))
					continue;
				/* the rest must still fit in the tiles left */
				long rest = seams_greedy(s - o, b, len, o, f, nf, NULL, max);
				if (rest >= 0 && rest <= n - k - 1) {
					out[k] = s;
					found = 1;
				}
			}
		}
		if (!found)
			return seams_greedy(a, b, len, o, f, nf, out, max);
		start = out[k] - o;
	}
	return n;
}

static int cmp_span(const void *a, const void *b)
{
	const span *x = a, *y = b;
	if (x->lo != y->lo)
		return x->lo < y->lo ? -1 : 1;
	return (x->hi > y->hi) - (x->hi < y->hi);
}

static size_t merge_spans(span *s, size_t n)
{
	if (!n)
		return 0;
	qsort(s, n, sizeof *s, cmp_span);
	size_t m = 0;
	for (size_t i = 1; i < n; i++) {
		if (s[i].lo <= s[m].hi) {
			if (s[i].hi > s[m].hi)
				s[m].hi = s[i].hi;
		} else {
			s[++m] = s[i];
		}
	}
	return m + 1;
}

/* Forbidden spans along x (axis 0) or y (axis 1): every hole with its
 * keep-out and label, and with whole_array the array and the glyph too. */
static size_t forbidden(const layout *L, int axis, int whole_array, span *s)
{
	const plenum_design *d = L->d;
	size_t n = 0;
	for (size_t i = 0; i < d->nholes; i++) {
		double c = axis ? d->holes[i].y : d->holes[i].x, k = L->r[i] + KEEP_OUT + 0.5 * MM;
		span a = {c - k, c + k};
		span b = {(axis ? L->lab[i].y0 : L->lab[i].x0) - 0.5 * MM,
		          (axis ? L->lab[i].y1 : L->lab[i].x1) + 0.5 * MM};
		s[n++] = a;
		s[n++] = b;
	}
	if (whole_array) {
		double hx, hy;
		plenum_region_half_extent(&d->region, &hx, &hy);
		double h = (axis ? hy : hx) + 1 * MM;
		span r = {-h, h};
		span g = {(axis ? L->gy + GLYPH_Y0 : L->gx + GLYPH_X0) - 1 * MM,
		          (axis ? L->gy + GLYPH_Y1 : L->gx + GLYPH_X1) + 1 * MM};
		s[n++] = r;
		s[n++] = g;
	}
	return merge_spans(s, n);
}

typedef struct {
	long nx, ny;   /* seams; -1 when impossible */
	double W, H;   /* page */
} tiling;

static int tile_axes(layout *L, double W, double H, tiling *t, double *xs, double *ys, size_t max)
{
	size_t n = 2 * L->d->nholes + 2;
	span *s = malloc(n * sizeof *s);
	if (!s)
		return oom();
	double cw = W - 2 * L->o.margin, ch = H - 2 * L->o.margin - HEADER - TILE_RULER;
	t->W = W;
	t->H = H;
	t->nx = t->ny = -1;
	for (int whole = 1; whole >= 0 && t->nx < 0; whole--) {
		size_t nf = forbidden(L, 0, whole, s);
		t->nx = seams_1d(L->canvas.x0, L->canvas.x1, cw, OVERLAP_HALF, s, nf, xs, max);
	}
	for (int whole = 1; whole >= 0 && t->ny < 0; whole--) {
		size_t nf = forbidden(L, 1, whole, s);
		t->ny = seams_1d(L->canvas.y0, L->canvas.y1, ch, OVERLAP_HALF, s, nf, ys, max);
	}
	free(s);
	return 0;
}

static int add_mark(layout *L, double x, double y)
{
	plenum_template_plan *p = &L->plan;
	plenum_template_mark *n = realloc(p->marks, (p->nmarks + 1) * sizeof *n);
	if (!n)
		return oom();
	p->marks = n;
	plenum_template_mark m = {x, y, MARK_ARM, MARK_RADIUS};
	n[p->nmarks++] = m;
	return 0;
}

/* Is a registration mark at (x, y) clear of the lines near it (the sheet
 * edges and the array outline), so that it reads as a crosshair? */
static int mark_clear(const layout *L, double x, double y)
{
	const plenum_design *d = L->d;
	double need = MARK_ARM + 1 * MM;
	double ex = fabs(fabs(x) - d->sheet.width / 2), ey = fabs(fabs(y) - d->sheet.height / 2);
	if ((ex < need && fabs(y) <= d->sheet.height / 2 + need) ||
	    (ey < need && fabs(x) <= d->sheet.width / 2 + need))
		return 0;
	if (d->region.shape == PLENUM_REGION_DISC)
		return fabs(hypot(x, y) - d->region.radius) >= need;
	double hx = d->region.width / 2, hy = d->region.height / 2;
	double rx = fabs(fabs(x) - hx), ry = fabs(fabs(y) - hy);
	return !((rx < need && fabs(y) <= hy + need) || (ry < need && fabs(x) <= hx + need));
}

/* Marks along a seam at coordinate s (vertical seam when along_y), two in
 * each cell between the crossing seams c[] (one in a short cell), each
 * moved along the seam until clear of other lines, and one at every
 * crossing that is clear. */
static int seam_marks(layout *L, int along_y, double s, const double *c, size_t nc, double lo,
                      double hi)
{
	int rc = 0;
	for (size_t k = 0; k <= nc && rc >= 0; k++) {
		double a = k == 0 ? lo : c[k - 1] + OVERLAP_HALF;
		double b = k == nc ? hi : c[k] - OVERLAP_HALF;
		double len = b - a;
		double at[2];
		int n = 0;
		if (len >= 8 * MARK_ARM) {
			at[n++] = a + len / 4;
			at[n++] = a + 3 * len / 4;
		} else if (len >= 3 * MARK_ARM) {
			at[n++] = a + len / 2;
		}
		for (int i = 0; i < n && rc >= 0; i++) {
			double reach = n == 2 ? len / 4 - MARK_ARM : len / 2 - MARK_ARM;
			for (double step = 0; step <= reach; step += 0.5 * MM) {
				double t = at[i] + step;
				if (along_y ? mark_clear(L, s, t) : mark_clear(L, t, s)) {
					rc = along_y ? add_mark(L, s, t) : add_mark(L, t, s);
					break;
				}
				t = at[i] - step;
				if (step > 0 && (along_y ? mark_clear(L, s, t) : mark_clear(L, t, s))) {
					rc = along_y ? add_mark(L, s, t) : add_mark(L, t, s);
					break;
				}
			}
		}
		if (k < nc && along_y && rc >= 0 && mark_clear(L, s, c[k]))
			rc = add_mark(L, s, c[k]);
	}
	return rc;
}

static void tile_name(char *buf, size_t n, int row, int col)
{
	char letters[8];
	int k = 0, r = row;
	char tmp[8];
	do {
		tmp[k++] = (char)('A' + r % 26);
		r = r / 26 - 1;
	} while (r >= 0 && k < 6);
	for (int i = 0; i < k; i++)
		letters[i] = tmp[k - 1 - i];
	letters[k] = '\0';
	snprintf(buf, n, "%s%d", letters, col + 1);
}

/* Key pages: title, rulers, the tile map, then the legend in columns,
 * continued on further pages if it must. */
static int key_pages(layout *L, double W, double H, int map)
{
	size_t pg;
	int rc = add_page(L, PLENUM_PAGE_KEY, W, H, &pg);
	if (rc < 0)
		return rc;
	double y = L->o.margin, x = L->o.margin;
	if (W - 2 * L->o.margin < fmax(fmax(TB_MAX, L->rx_w), L->l_w) ||
	    H - 2 * L->o.margin < L->tb_h + L->rx_h + L->ry_h + 3 * GAP + L->l_head + L->l_row)
		return plenum_error(PLENUM_EINPUT, "%s is too small for the template's key (title, "
		                    "rulers and legend); use at least 140 mm x 220 mm", L->paper_name);
	L->have_title = 1;
	L->title_page = pg;
	L->title_x = x;
	L->title_y = y;
	y += L->tb_h + GAP;
	if ((rc = place_x_rulers(L, pg, x, y)) < 0)
		return rc;
	y += L->rx_h + GAP;
	if ((rc = place_y_ruler(L, pg, x, y, 100 * MM)) < 0 ||
	    (rc = place_y_ruler(L, pg, x + L->ry_w + GAP, y, 4 * INCH)) < 0)
		return rc;
	double right = x + 2 * L->ry_w + 3 * GAP;
	if (map && W - L->o.margin - right >= 30 * MM) {
		L->have_map = 1;
		L->map_page = pg;
		L->map_x = right;
		L->map_y = y;
	}
	y += L->ry_h + GAP;
	size_t n = legend_count(L), first = 0;
	size_t cols = (size_t)((W - 2 * L->o.margin + GAP) / (L->l_w + GAP));
	while (first < n) {
		double room = H - L->o.margin - y;
		size_t per = room >= L->l_head + L->l_row ? (size_t)((room - L->l_head) / L->l_row) : 0;
		if (per == 0) {
			if ((rc = add_page(L, PLENUM_PAGE_KEY, W, H, &pg)) < 0)
				return rc;
			y = L->o.margin;
			continue;
		}
		for (size_t c = 0; c < cols && first < n; c++) {
			size_t count = n - first < per ? n - first : per;
			if ((rc = add_legend_part(L, pg, x + (double)c * (L->l_w + GAP), y, first, count)) < 0)
				return rc;
			first += count;
		}
		y = H;
	}
	return 0;
}

static int tiled_pages(layout *L)
{
	int rc = 0;
	size_t max = TILES_MAX;
	double *xs[2] = {malloc(max * sizeof(double)), malloc(max * sizeof(double))};
	double *ys[2] = {malloc(max * sizeof(double)), malloc(max * sizeof(double))};
	tiling t[2];
	char line[200];
	if (!xs[0] || !xs[1] || !ys[0] || !ys[1]) {
		rc = oom();
		goto done;
	}
	double pw = L->o.paper_width, ph = L->o.paper_height;
	double P = pw, Q = ph; /* as given first (portrait for named papers), then turned */
	if ((rc = tile_axes(L, P, Q, &t[0], xs[0], ys[0], max)) < 0 ||
	    (rc = tile_axes(L, Q, P, &t[1], xs[1], ys[1], max)) < 0)
		goto done;
	int best = -1;
	long best_n = 0;
	for (int k = 0; k < 2; k++) {
		if (t[k].nx < 0 || t[k].ny < 0)
			continue;
		long n = (t[k].nx + 1) * (t[k].ny + 1);
		if (best < 0 || n < best_n) {
			best = k;
			best_n = n;
		}
	}
	if (best < 0 || best_n > TILES_MAX) {
		rc = plenum_error(PLENUM_EINPUT,
		                  best < 0 ? "the sheet cannot be tiled on %s without cutting a hole; "
		                             "use a larger --paper"
		                           : "the sheet would take more than 400 tiles of %s; use a larger --paper",
		                  L->paper_name);
		goto done;
	}
	L->nxs = (size_t)t[best].nx;
	L->nys = (size_t)t[best].ny;
	L->xs = xs[best];
	L->ys = ys[best];
	xs[best] = ys[best] = NULL;
	L->tile_w = t[best].W;
	L->tile_h = t[best].H;
	if (L->tile_w - 2 * L->o.margin < L->rh_w) {
		rc = plenum_error(PLENUM_EINPUT,
		                  "a tile of %s is %.1f mm wide inside its %.1f mm margins: too narrow for "
		                  "its %.1f mm ruler; use a smaller --margin or a larger --paper",
		                  L->paper_name, (L->tile_w - 2 * L->o.margin) / MM, L->o.margin / MM,
		                  L->rh_w / MM);
		goto done;
	}
	int cols = (int)L->nxs + 1, rows = (int)L->nys + 1;
	L->plan.rows = rows;
	L->plan.cols = cols;
	L->plan.overlap = 2 * OVERLAP_HALF;

	fmt(line, sizeof line, "This key and %d tile%s (%d x %d) on %s%s: overlap the dashed bands, "
	    "crosshairs on crosshairs", rows * cols, rows * cols == 1 ? "" : "s", rows, cols,
	    L->paper_name, t[best].W > t[best].H ? " landscape" : "");
	title_lines(L, line);
	if ((rc = key_pages(L, P, Q, 1)) < 0)
		goto done;

	rect C = L->canvas;
	for (int r = 0; r < rows; r++) {
		int j = rows - 1 - r; /* y cell from the bottom */
		for (int c = 0; c < cols; c++) {
			size_t pg;
			if ((rc = add_page(L, PLENUM_PAGE_TILE, L->tile_w, L->tile_h, &pg)) < 0)
				goto done;
			plenum_template_page *p = &L->plan.pages[pg];
			p->row = r;
			p->col = c;
			p->x0 = c == 0 ? C.x0 : L->xs[c - 1] - OVERLAP_HALF;
			p->x1 = c == cols - 1 ? C.x1 : L->xs[c] + OVERLAP_HALF;
			p->y0 = j == 0 ? C.y0 : L->ys[j - 1] - OVERLAP_HALF;
			p->y1 = j == rows - 1 ? C.y1 : L->ys[j] + OVERLAP_HALF;
			p->origin_x = L->o.margin - p->x0;
			p->origin_y = L->o.margin + HEADER + p->y1;
			if ((rc = tile_rulers(L, pg)) < 0)
				goto done;
		}
	}
	for (size_t k = 0; k < L->nxs && rc >= 0; k++)
		rc = seam_marks(L, 1, L->xs[k], L->ys, L->nys, C.y0, C.y1);
	for (size_t k = 0; k < L->nys && rc >= 0; k++)
		rc = seam_marks(L, 0, L->ys[k], L->xs, L->nxs, C.x0, C.x1);
	if (rc < 0)
		goto done;
	size_t first_tile = L->plan.npages - (size_t)(rows * cols);
	for (size_t i = 0; i < L->d->nholes; i++) {
		const plenum_hole *h = &L->d->holes[i];
		size_t c = 0, j = 0;
		while (c < L->nxs && L->xs[c] < h->x)
			c++;
		while (j < L->nys && L->ys[j] < h->y)
			j++;
		size_t r = (size_t)rows - 1 - j;
		L->plan.hole_page[i] = first_tile + r * (size_t)cols + c;
	}
done:
	for (int k = 0; k < 2; k++) {
		free(xs[k]);
		free(ys[k]);
	}
	return rc;
}

static void format_date(layout *L)
{
	const plenum_design *d = L->d;
	L->date[0] = L->iso_date[0] = L->pdf_date[0] = '\0';
	int y, mo, da, hh = 0, mi = 0, ss = 0, with_time = 0;
	if (d->date[0]) {
		if (sscanf(d->date, "%4d-%2d-%2d", &y, &mo, &da) != 3)
			return;
	} else if (L->o.source_date_epoch >= 0) {
		time_t t = (time_t)L->o.source_date_epoch;
		struct tm tm;
		if (!gmtime_r(&t, &tm))
			return;
		y = tm.tm_year + 1900;
		mo = tm.tm_mon + 1;
		da = tm.tm_mday;
		hh = tm.tm_hour;
		mi = tm.tm_min;
		ss = tm.tm_sec;
		with_time = 1;
	} else {
		return;
	}
	if (y < 1 || y > 9999 || mo < 1 || mo > 12 || da < 1 || da > 31)
		return;
	fmt(L->date, sizeof L->date, "%04d-%02d-%02d", y, mo, da);
	if (with_time) {
		fmt(L->iso_date, sizeof L->iso_date, "%04d-%02d-%02dT%02d:%02d:%02dZ", y, mo, da, hh, mi, ss);
		fmt(L->pdf_date, sizeof L->pdf_date, "D:%04d%02d%02d%02d%02d%02dZ", y, mo, da, hh, mi, ss);
	} else {
		fmt(L->iso_date, sizeof L->iso_date, "%04d-%02d-%02d", y, mo, da);
		fmt(L->pdf_date, sizeof L->pdf_date, "D:%04d%02d%02d", y, mo, da);
	}
}

static int make_layout(layout *L, const plenum_design *d, const plenum_template_options *opts)
{
	plenum_template_options def = PLENUM_TEMPLATE_OPTIONS_INIT;
	memset(L, 0, sizeof *L);
	L->d = d;
	L->o = opts ? *opts : def;
	L->patch = L->o.patch_only;
	int rc = 0;
	size_t n = d->nholes;

	if ((unsigned)L->o.format > PLENUM_TEMPLATE_PNG)
		return plenum_error(PLENUM_EINPUT, "unknown template format");
	if (L->o.format == PLENUM_TEMPLATE_PNG && !(L->o.dpi >= 10 && L->o.dpi <= 4800))
		return plenum_error(PLENUM_EINPUT, "a PNG's resolution must lie between 10 and 4800 dpi");
	if ((unsigned)L->o.paper > PLENUM_PAPER_CUSTOM)
		return plenum_error(PLENUM_EINPUT, "unknown paper");
	if (!(L->o.margin >= MARGIN_MIN && L->o.margin <= MARGIN_MAX))
		return plenum_error(PLENUM_EINPUT, "the page margin must lie between 2 mm and 60 mm (it is %g mm)",
		                    L->o.margin / MM);
	if (L->o.paper != PLENUM_PAPER_CUSTOM)
		plenum_paper_size(L->o.paper, &L->o.paper_width, &L->o.paper_height);
	if (!(L->o.paper_width >= PLENUM_PAPER_SIDE_MIN && L->o.paper_width <= PLENUM_PAPER_SIDE_MAX &&
	      L->o.paper_height >= PLENUM_PAPER_SIDE_MIN && L->o.paper_height <= PLENUM_PAPER_SIDE_MAX))
		return plenum_error(PLENUM_EINPUT, "each side of the paper must lie between 140 mm and 5 m");
	if (L->o.paper == PLENUM_PAPER_CUSTOM)
		fmt(L->paper_name, sizeof L->paper_name, "%.1f x %.1f mm paper", L->o.paper_width / MM,
		    L->o.paper_height / MM);
	else
		fmt(L->paper_name, sizeof L->paper_name, "%s", plenum_paper_to_string(L->o.paper));
	if (!(d->sheet.width > 0 && d->sheet.height > 0 && d->sheet.width <= CANVAS_MAX &&
	      d->sheet.height <= CANVAS_MAX))
		return plenum_error(PLENUM_EINPUT, "design '%s': the sheet must be between 0 and 10 m a side",
		                    d->name);
	for (size_t i = 0; i < n; i++) {
		const plenum_hole *h = &d->holes[i];
		if (!isfinite(h->x) || !isfinite(h->y) || fabs(h->x) > CANVAS_MAX || fabs(h->y) > CANVAS_MAX)
			return plenum_error(PLENUM_EINPUT, "design '%s': hole %d lies beyond any sheet", d->name,
			                    h->id);
	}

	size_t nn = n ? n : 1;
	L->r = calloc(nn, sizeof *L->r);
	L->bad = calloc(nn, 1);
	L->lab = calloc(nn, sizeof *L->lab);
	L->num_text = calloc(nn, sizeof *L->num_text);
	L->drill_text = calloc(nn, sizeof *L->drill_text);
	L->num_w = calloc(nn, sizeof *L->num_w);
	L->plan.hole_page = calloc(nn, sizeof *L->plan.hole_page);
	L->plan.hole_number = calloc(nn, sizeof *L->plan.hole_number);
	L->ms = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
	L->m = cairo_create(L->ms);
	if (!L->r || !L->bad || !L->lab || !L->num_text || !L->drill_text || !L->num_w ||
	    !L->plan.hole_page || !L->plan.hole_number || cairo_status(L->m))
		return oom();
	L->plan.nholes = n;
	plenum_render_font_options(L->m);
	cairo_scale(L->m, PT_PER_M, PT_PER_M);
	{
		cairo_text_extents_t e;
		set_font(L->m, 1.0, 0);
		cairo_text_extents(L->m, "0123456789#", &e);
		L->digit_h = -e.y_bearing;
		if (!(L->digit_h > 0.3 && L->digit_h < 1.2))
			L->digit_h = 0.73;
	}

	if ((rc = check_design(L)) < 0 || (rc = plenum_template_hole_numbers(L->plan.hole_number, d)) < 0)
		return rc;
	for (size_t i = 0; i < n; i++) {
		const plenum_hole *h = &d->holes[i];
		L->r[i] = plenum_hole_diameter(h) / 2;
		fmt(L->num_text[i], sizeof L->num_text[i], "%d", L->plan.hole_number[i]);
		if (plenum_drill_diameter(h->drill) > 0) {
			char dn[PLENUM_DRILL_NAME_MAX];
			fmt(L->drill_text[i], sizeof L->drill_text[i], " %s", plenum_drill_name(dn, sizeof dn, h->drill));
		} else
			fmt(L->drill_text[i], sizeof L->drill_text[i], " #%d?", h->drill);
		L->num_w[i] = text_width(L->m, L->num_text[i], FS_LABEL, 1);
	}
	if ((rc = place_labels(L)) < 0 || (rc = legend_rows(L)) < 0)
		return rc;
	frame_drawing(L);
	if (L->canvas.x1 - L->canvas.x0 > CANVAS_MAX || L->canvas.y1 - L->canvas.y0 > CANVAS_MAX)
		return plenum_error(PLENUM_EINPUT, "design '%s' spans more than 10 m", d->name);
	format_date(L);
	ruler_sizes(L);

	plenum_page_kind kind = L->patch ? PLENUM_PAGE_PATCH : PLENUM_PAGE_SINGLE;
	double pw = L->o.paper_width, ph = L->o.paper_height;
	double P = pw, Q = ph; /* as given first (portrait for named papers), then turned */
	char line[200];
	fmt(line, sizeof line, "One page, %s", L->paper_name);
	title_lines(L, line);
	int fits = 0;
	double fw = P, fh = Q;
	if ((rc = try_single(L, P, Q, kind, 0, 1)) < 0)
		return rc;
	if (rc == 1) {
		fits = 1;
	} else if ((rc = try_single(L, Q, P, kind, 0, 1)) < 0) {
		return rc;
	} else if (rc == 1) {
		fits = 1;
		fw = Q;
		fh = P;
	}
	if (fits) {
		if (fw > fh)
			fmt(line, sizeof line, "One page, %s landscape", L->paper_name);
		title_lines(L, line);
		if ((rc = try_single(L, fw, fh, kind, 1, 1)) < 0)
			return rc;
	} else if (L->o.format != PLENUM_TEMPLATE_PDF) {
		title_lines(L, "One page sized to the sheet and its key");
		if ((rc = compact_page(L, kind)) < 0)
			return rc;
	} else if (L->patch) {
		/* the array alone on a page, after a key page */
		int alone = try_single(L, P, Q, kind, 0, 0);
		int turned = alone == 1 ? 0 : try_single(L, Q, P, kind, 0, 0);
		if (alone != 1 && turned != 1)
			return plenum_error(PLENUM_EINPUT,
			                    "the array with its marks (%.0f x %.0f mm) does not fit on %s; "
			                    "use a larger --paper or leave out --patch-only",
			                    (L->canvas.x1 - L->canvas.x0) / MM, (L->canvas.y1 - L->canvas.y0) / MM,
			                    L->paper_name);
		fmt(line, sizeof line, "This key and the array on the next page, %s", L->paper_name);
		title_lines(L, line);
		if ((rc = key_pages(L, P, Q, 0)) < 0)
			return rc;
		if ((rc = alone == 1 ? try_single(L, P, Q, kind, 1, 0) : try_single(L, Q, P, kind, 1, 0)) < 0)
			return rc;
	} else {
		return tiled_pages(L);
	}
	/* one drawing page: the last one */
	size_t draw = L->plan.npages - 1;
	plenum_template_page *pg = &L->plan.pages[draw];
	pg->x0 = L->canvas.x0;
	pg->y0 = L->canvas.y0;
	pg->x1 = L->canvas.x1;
	pg->y1 = L->canvas.y1;
	for (size_t i = 0; i < n; i++)
		L->plan.hole_page[i] = draw;
	return 0;
}

int plenum_template_plan_make(plenum_template_plan *out, const plenum_design *d,
                              const plenum_template_options *opts)
{
	plenum_template_plan e = PLENUM_TEMPLATE_PLAN_INIT;
	layout L;
	*out = e;
	int rc = make_layout(&L, d, opts);
	if (rc >= 0) {
		*out = L.plan;
		L.plan = e;
		rc = 0;
	}
	layout_free(&L);
	return rc;
}

/* ---- drawing ---- */

typedef struct {
	const layout *L;
	cairo_t *cr;
	double ox, oy; /* page position of the design origin */
} pen;

static double PX(const pen *p, double x) { return p->ox + x; }
static double PY(const pen *p, double y) { return p->oy - y; }

static void ink(cairo_t *cr, int red)
{
	if (red)
		cairo_set_source_rgb(cr, 0.85, 0, 0);
	else
		cairo_set_source_rgb(cr, 0, 0, 0);
}

/* Text with its baseline starting at (x, y); align 0 left, 1 centre, 2 right. */
static void text(const layout *L, cairo_t *cr, double x, double y, const char *s, double size,
                 int bold, int align)
{
	set_font(cr, size, bold);
	if (align) {
		cairo_text_extents_t e;
		cairo_text_extents(cr, s, &e);
		x -= align == 1 ? e.x_advance / 2 : e.x_advance;
	}
	cairo_new_path(cr);
	cairo_move_to(cr, x, y);
	if (L->text_paths) {
		cairo_text_path(cr, s);
		cairo_fill(cr);
	} else {
		cairo_show_text(cr, s);
		cairo_new_path(cr);
	}
}

static void rotated_text(const layout *L, cairo_t *cr, double x, double y, double angle,
                         const char *s, double size, int bold)
{
	cairo_save(cr);
	cairo_translate(cr, x, y);
	cairo_rotate(cr, angle);
	text(L, cr, 0, 0, s, size, bold, 1);
	cairo_restore(cr);
}

static void line(cairo_t *cr, double x0, double y0, double x1, double y1)
{
	cairo_move_to(cr, x0, y0);
	cairo_line_to(cr, x1, y1);
	cairo_stroke(cr);
}

/* An arrow from (x0, y0) to (x1, y1), page coordinates, head at the end. */
static void arrow(cairo_t *cr, double x0, double y0, double x1, double y1)
{
	double len = hypot(x1 - x0, y1 - y0), ux = (x1 - x0) / len, uy = (y1 - y0) / len;
	double head = 1.6 * MM, half = 0.6 * MM;
	line(cr, x0, y0, x1 - ux * head * 0.8, y1 - uy * head * 0.8);
	cairo_move_to(cr, x1, y1);
	cairo_line_to(cr, x1 - ux * head - uy * half, y1 - uy * head + ux * half);
	cairo_line_to(cr, x1 - ux * head + uy * half, y1 - uy * head - ux * half);
	cairo_close_path(cr);
	cairo_fill(cr);
}

/* A dashed line drawn as separate strokes: cairo drops a dash pattern
 * whose lengths are small in user units (ours are metres). */
static void dashed_line(cairo_t *cr, double x0, double y0, double x1, double y1, double on,
                        double off)
{
	double len = hypot(x1 - x0, y1 - y0);
	if (!(len > 0))
		return;
	double ux = (x1 - x0) / len, uy = (y1 - y0) / len;
	cairo_new_path(cr);
	for (double t = 0; t < len; t += on + off) {
		double e = t + on < len ? t + on : len;
		cairo_move_to(cr, x0 + ux * t, y0 + uy * t);
		cairo_line_to(cr, x0 + ux * e, y0 + uy * e);
	}
	cairo_stroke(cr);
}

static void dashed_circle(cairo_t *cr, double x, double y, double r, double on, double off)
{
	double circ = 2 * M_PI * r;
	int n = (int)floor(circ / (on + off));
	if (n < 4)
		n = 4;
	double step = 2 * M_PI / n, arc = step * on / (on + off);
	cairo_new_path(cr);
	for (int k = 0; k < n; k++) {
		cairo_new_sub_path(cr);
		cairo_arc(cr, x, y, r, k * step, k * step + arc);
	}
	cairo_stroke(cr);
}

/* Clips out every hole's keep-out circle and label, so that no other line
 * comes near a circle the tests and the punch rely on.  The page runs one
 * way round and the cut-outs the other, under the nonzero rule: cairo's SVG
 * puts clip-rule on the clipped group, where renderers ignore it. */
static void keep_out_clip(const pen *p, double W, double H)
{
	const layout *L = p->L;
	cairo_t *cr = p->cr;
	cairo_new_path(cr);
	cairo_rectangle(cr, -1, -1, W + 2, H + 2);
	for (size_t i = 0; i < L->d->nholes; i++) {
		const plenum_hole *h = &L->d->holes[i];
		double k = (L->r[i] > 0 ? L->r[i] : 1 * MM) + KEEP_OUT;
		double x = PX(p, h->x), y = PY(p, h->y);
		cairo_new_sub_path(cr);
		cairo_arc_negative(cr, x, y, k, 2 * M_PI, 0);
		cairo_close_path(cr);
		rect b = rect_grow(L->lab[i], 0.2 * MM);
		cairo_move_to(cr, PX(p, b.x0), PY(p, b.y1));
		cairo_line_to(cr, PX(p, b.x0), PY(p, b.y0));
		cairo_line_to(cr, PX(p, b.x1), PY(p, b.y0));
		cairo_line_to(cr, PX(p, b.x1), PY(p, b.y1));
		cairo_close_path(cr);
	}
	cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
	cairo_clip(cr);
}

static void draw_glyph(const pen *p)
{
	const layout *L = p->L;
	cairo_t *cr = p->cr;
	double x = PX(p, L->gx), y = PY(p, L->gy);
	ink(cr, 0);
	cairo_set_line_width(cr, 0.2 * MM);
	arrow(cr, x, y, x + GLYPH_ARROW, y);
	arrow(cr, x, y, x, y - GLYPH_ARROW);
	text(L, cr, x + GLYPH_ARROW + 0.8 * MM, y + 0.35 * FS_TEXT, "+x", FS_TEXT, 1, 0);
	text(L, cr, x + 0.8 * MM, y - GLYPH_ARROW - 0.6 * MM, "+y", FS_TEXT, 1, 0);
	text(L, cr, x - 0.5 * MM, y + 3.6 * MM, "TOP SIDE UP", FS_LABEL * 0.9, 1, 0);
}

static void draw_centre(const pen *p)
{
	cairo_t *cr = p->cr;
	double x = PX(p, 0), y = PY(p, 0);
	ink(cr, 0);
	cairo_set_line_width(cr, 0.15 * MM);
	line(cr, x - 6 * MM, y, x + 6 * MM, y);
	line(cr, x, y - 6 * MM, x, y + 6 * MM);
	cairo_new_sub_path(cr);
	cairo_arc(cr, x, y, 2.5 * MM, 0, 2 * M_PI);
	cairo_stroke(cr);
}

static void draw_region(const pen *p)
{
	const plenum_design *d = p->L->d;
	cairo_t *cr = p->cr;
	double on = 3 * MM, off = 1.5 * MM;
	ink(cr, 0);
	cairo_set_line_width(cr, W_REGION);
	if (d->region.shape == PLENUM_REGION_DISC) {
		dashed_circle(cr, PX(p, 0), PY(p, 0), d->region.radius, on, off);
		return;
	}
	double x0 = PX(p, -d->region.width / 2), x1 = PX(p, d->region.width / 2);
	double y0 = PY(p, d->region.height / 2), y1 = PY(p, -d->region.height / 2);
	dashed_line(cr, x0, y0, x1, y0, on, off);
	dashed_line(cr, x1, y0, x1, y1, on, off);
	dashed_line(cr, x1, y1, x0, y1, on, off);
	dashed_line(cr, x0, y1, x0, y0, on, off);
}

static void draw_dims(const pen *p)
{
	const layout *L = p->L;
	const plenum_design *d = L->d;
	cairo_t *cr = p->cr;
	double hx, hy;
	plenum_region_half_extent(&d->region, &hx, &hy);
	double sx = d->sheet.width / 2, sy = d->sheet.height / 2;
	char a[120], b[120];
	ink(cr, 0);
	cairo_set_line_width(cr, 0.15 * MM);
	for (int side = 0; side < 4; side++) {
		int horizontal = side < 2;
		double sgn = side % 2 ? -1 : 1;
		double edge = horizontal ? hx : hy, half = horizontal ? sx : sy;
		double out = horizontal ? (sgn > 0 ? L->core.x1 : -L->core.x0)
		                        : (sgn > 0 ? L->core.y1 : -L->core.y0);
		fmt(a, sizeof a, "sheet edge %.2f mm (%.3f in) beyond the array", (half - edge) / MM,
		    (half - edge) / INCH);
		fmt(b, sizeof b, "%.2f mm (%.3f in) from the centre", half / MM, half / INCH);
		double tip = out + 5 * MM, t1 = out + 9 * MM, t2 = t1 + FS_LABEL * LEAD;
		if (horizontal) {
			arrow(cr, PX(p, sgn * edge), PY(p, 0), PX(p, sgn * tip), PY(p, 0));
			double ang = sgn > 0 ? M_PI / 2 : -M_PI / 2;
			rotated_text(L, cr, PX(p, sgn * t1), PY(p, 0), ang, a, FS_LABEL, 0);
			rotated_text(L, cr, PX(p, sgn * t2), PY(p, 0), ang, b, FS_LABEL, 0);
		} else {
			arrow(cr, PX(p, 0), PY(p, sgn * edge), PX(p, 0), PY(p, sgn * tip));
			double base1 = sgn > 0 ? PY(p, t1) : PY(p, -t1) + FS_LABEL * 0.75;
			double base2 = sgn > 0 ? PY(p, t2) : PY(p, -t2) + FS_LABEL * 0.75;
			text(L, cr, PX(p, 0), base1, a, FS_LABEL, 0, 1);
			text(L, cr, PX(p, 0), base2, b, FS_LABEL, 0, 1);
		}
	}
}

static void draw_mark(cairo_t *cr, double x, double y, const plenum_template_mark *m)
{
	ink(cr, 0);
	cairo_set_line_width(cr, W_THIN);
	line(cr, x - m->arm, y, x + m->arm, y);
	line(cr, x, y - m->arm, x, y + m->arm);
	cairo_new_sub_path(cr);
	cairo_arc(cr, x, y, m->radius, 0, 2 * M_PI);
	cairo_stroke(cr);
}

static void draw_bands(const pen *p, const plenum_template_page *pg)
{
	const layout *L = p->L;
	cairo_t *cr = p->cr;
	cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
	cairo_set_line_width(cr, W_THIN);
	int rows = L->plan.rows, j = rows - 1 - pg->row;
	double edges[4][2];
	int ne = 0;
	if (pg->col > 0) {
		edges[ne][0] = L->xs[pg->col - 1] - OVERLAP_HALF;
		edges[ne++][1] = 0;
		edges[ne][0] = L->xs[pg->col - 1] + OVERLAP_HALF;
		edges[ne++][1] = 0;
	}
	if (pg->col < L->plan.cols - 1) {
		edges[ne][0] = L->xs[pg->col] - OVERLAP_HALF;
		edges[ne++][1] = 0;
		edges[ne][0] = L->xs[pg->col] + OVERLAP_HALF;
		edges[ne++][1] = 0;
	}
	for (int k = 0; k < ne; k++)
		dashed_line(cr, PX(p, edges[k][0]), PY(p, pg->y1), PX(p, edges[k][0]), PY(p, pg->y0),
		            1.5 * MM, 1.5 * MM);
	ne = 0;
	if (j > 0) {
		edges[ne++][0] = L->ys[j - 1] - OVERLAP_HALF;
		edges[ne++][0] = L->ys[j - 1] + OVERLAP_HALF;
	}
	if (j < rows - 1) {
		edges[ne++][0] = L->ys[j] - OVERLAP_HALF;
		edges[ne++][0] = L->ys[j] + OVERLAP_HALF;
	}
	for (int k = 0; k < ne; k++)
		dashed_line(cr, PX(p, pg->x0), PY(p, edges[k][0]), PX(p, pg->x1), PY(p, edges[k][0]),
		            1.5 * MM, 1.5 * MM);
}

static void draw_hole(const pen *p, size_t i)
{
	const layout *L = p->L;
	const plenum_hole *h = &L->d->holes[i];
	cairo_t *cr = p->cr;
	double x = PX(p, h->x), y = PY(p, h->y), r = L->r[i];
	ink(cr, L->bad[i]);
	if (r > 0) {
		cairo_set_line_width(cr, W_HOLE);
		cairo_new_path(cr);
		cairo_arc(cr, x, y, r, 0, 2 * M_PI);
		cairo_close_path(cr);
		cairo_stroke(cr);
		cairo_set_line_width(cr, W_CROSS);
		line(cr, x - 0.5 * r, y, x + 0.5 * r, y);
		line(cr, x, y - 0.5 * r, x, y + 0.5 * r);
	} else {
		/* not a number drill: a red X where it would be */
		cairo_set_line_width(cr, 0.15 * MM);
		line(cr, x - 1 * MM, y - 1 * MM, x + 1 * MM, y + 1 * MM);
		line(cr, x - 1 * MM, y + 1 * MM, x + 1 * MM, y - 1 * MM);
	}
	double bx = PX(p, L->lab[i].x0), by = PY(p, L->lab[i].y0);
	text(L, cr, bx, by, L->num_text[i], FS_LABEL, 1, 0);
	text(L, cr, bx + L->num_w[i], by, L->drill_text[i], FS_LABEL, 0, 0);
}

/* The sheet (or the array) at 1:1 on page `page`. */
static void draw_drawing(const layout *L, cairo_t *cr, size_t page)
{
	const plenum_template_page *pg = &L->plan.pages[page];
	const plenum_design *d = L->d;
	pen p = {L, cr, pg->origin_x, pg->origin_y};
	cairo_save(cr);
	if (pg->kind == PLENUM_PAGE_TILE) {
		cairo_rectangle(cr, PX(&p, pg->x0), PY(&p, pg->y1), pg->x1 - pg->x0, pg->y1 - pg->y0);
		cairo_clip(cr);
	}
	cairo_save(cr);
	keep_out_clip(&p, pg->width, pg->height);
	if (!L->patch) {
		ink(cr, 0);
		cairo_set_line_width(cr, W_SHEET);
		cairo_rectangle(cr, PX(&p, -d->sheet.width / 2), PY(&p, d->sheet.height / 2),
		                d->sheet.width, d->sheet.height);
		cairo_stroke(cr);
	}
	draw_region(&p);
	draw_centre(&p);
	draw_glyph(&p);
	if (L->patch)
		draw_dims(&p);
	if (pg->kind == PLENUM_PAGE_TILE)
		draw_bands(&p, pg);
	ink(cr, 1);
	cairo_set_line_width(cr, 0.2 * MM);
	for (size_t k = 0; k < L->npairs; k++) {
		const plenum_hole *a = &d->holes[L->pairs[k][0]], *b = &d->holes[L->pairs[k][1]];
		line(cr, PX(&p, a->x), PY(&p, a->y), PX(&p, b->x), PY(&p, b->y));
	}
	cairo_restore(cr);
	/* the marks lie in overlap bands, which no hole or label enters */
	for (size_t k = 0; k < L->plan.nmarks && pg->kind == PLENUM_PAGE_TILE; k++) {
		const plenum_template_mark *m = &L->plan.marks[k];
		if (m->x - m->arm >= pg->x0 && m->x + m->arm <= pg->x1 && m->y - m->arm >= pg->y0 &&
		    m->y + m->arm <= pg->y1)
			draw_mark(cr, PX(&p, m->x), PY(&p, m->y), m);
	}
	for (size_t i = 0; i < d->nholes; i++)
		if (L->plan.hole_page[i] == page)
			draw_hole(&p, i);
	cairo_restore(cr);
}

static void draw_title(const layout *L, cairo_t *cr)
{
	double y = L->title_y;
	for (size_t i = 0; i < L->ntitle; i++) {
		const title_line *t = &L->title[i];
		ink(cr, t->red);
		text(L, cr, L->title_x, y + t->size, t->text, t->size, t->bold, 0);
		y += t->size * LEAD;
	}
}

static void draw_ruler(const layout *L, cairo_t *cr, const plenum_template_ruler *r)
{
	int inch = r->length > 0.1;
	int steps = inch ? 64 : 100;
	double step = r->length / steps;
	/* a tile's rulers share a baseline, the inch ticks below it */
	int tile = L->plan.pages[r->page].kind == PLENUM_PAGE_TILE;
	double below = r->ny > 0 ? L->digit_h * FS_RULER : 0;
	char b[16];
	ink(cr, 0);
	cairo_set_line_width(cr, W_THIN);
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
	line(cr, r->x, r->y, r->x + r->dx * r->length, r->y + r->dy * r->length);
	for (int k = 0; k <= steps; k++) {
		double len;
		if (inch)
			len = k % 16 == 0 ? r->long_tick : k % 8 == 0 ? 2.5 * MM : k % 4 == 0 ? 2.0 * MM
			    : k % 2 == 0 ? 1.6 * MM : 1.2 * MM;
		else
			len = k % 10 == 0 ? r->long_tick : k % 5 == 0 ? 2.5 * MM : 1.5 * MM;
		double x = r->x + r->dx * step * k, y = r->y + r->dy * step * k;
		line(cr, x, y, x + r->nx * len, y + r->ny * len);
		if (len == r->long_tick) {
			fmt(b, sizeof b, "%d", inch ? k / 16 : tile ? k / 10 : k);
			double off = r->long_tick + 0.8 * MM;
			if (r->nx != 0)
				text(L, cr, x + r->nx * off, y + L->digit_h * FS_RULER / 2, b, FS_RULER, 0, 0);
			else
				text(L, cr, x, y + r->ny * off + below, b, FS_RULER, 0, 1);
		}
	}
	const char *cap = tile ? (inch ? "in" : "cm") : inch ? "4 in" : "100 mm";
	if (r->nx != 0)
		text(L, cr, r->x, r->y + 3.6 * MM, cap, FS_RULER, 1, 0);
	else if (tile)
		text(L, cr, r->x + 4 * INCH + 3 * MM, r->y + r->ny * 1.2 * MM + below, cap, FS_RULER, 1, 0);
	else
		text(L, cr, r->x + r->length + 3 * MM, r->y, cap, FS_RULER, 1, 0);
}

static void draw_legend(const layout *L, cairo_t *cr, const legend_part *lp)
{
	double x = lp->x, y = lp->y;
	ink(cr, 0);
	text(L, cr, x, y + FS_TEXT, "Drills, in drilling order", FS_TEXT, 1, 0);
	y += L->l_row;
	static const char *const heads[5] = {"Drill", "in", "mm", "Holes", "Numbers"};
	double cx = x;
	for (int c = 0; c < 5; c++) {
		text(L, cr, c == 0 || c == 4 ? cx : cx + L->lcol[c] - 3 * MM, y + FS_TEXT, heads[c], FS_TEXT,
		     1, c == 0 || c == 4 ? 0 : 2);
		cx += L->lcol[c];
	}
	cairo_set_line_width(cr, W_THIN);
	line(cr, x, y + L->l_row - 0.25 * FS_TEXT, x + L->l_w, y + L->l_row - 0.25 * FS_TEXT);
	y += L->l_row;
	if (L->nrows == 0) {
		text(L, cr, x, y + FS_TEXT, "no holes", FS_TEXT, 0, 0);
		return;
	}
	for (size_t k = lp->first; k < lp->first + lp->count; k++) {
		const legend_row *row = &L->rows[k];
		char cell[5][72];
		double in = plenum_drill_inches(row->drill);
		{
			char dn[PLENUM_DRILL_NAME_MAX];
			if (row->bad)
				fmt(cell[0], sizeof cell[0], "#%d?", row->drill);
			else
				fmt(cell[0], sizeof cell[0], "%s", plenum_drill_name(dn, sizeof dn, row->drill));
		}
		fmt(cell[1], sizeof cell[1], "%.4f", in);
		fmt(cell[2], sizeof cell[2], "%.3f", in * 25.4);
		fmt(cell[3], sizeof cell[3], "%zu", row->count);
		fmt(cell[4], sizeof cell[4], "%s", row->numbers);
		ink(cr, row->bad);
		cx = x;
		for (int c = 0; c < 5; c++) {
			int left = c == 0 || c == 4;
			text(L, cr, left ? cx : cx + L->lcol[c] - 3 * MM, y + FS_TEXT, cell[c], FS_TEXT, c == 0,
			     left ? 0 : 2);
			cx += L->lcol[c];
		}
		y += L->l_row;
	}
}

static void draw_map(const layout *L, cairo_t *cr)
{
	rect C = L->canvas;
	double avail_w = fmin(MAP_W, L->plan.pages[L->map_page].width - L->o.margin - L->map_x);
	double top = L->map_y + FS_TEXT * LEAD;
	double s = fmin(avail_w / (C.x1 - C.x0), (MAP_H - FS_TEXT * LEAD) / (C.y1 - C.y0));
	double ox = L->map_x - C.x0 * s, oy = top + C.y1 * s;
	const plenum_design *d = L->d;
	char name[16];
	ink(cr, 0);
	text(L, cr, L->map_x, L->map_y + FS_TEXT, "How the tiles fit (not to scale)", FS_TEXT, 1, 0);
	cairo_set_line_width(cr, 0.2 * MM);
	cairo_rectangle(cr, ox - d->sheet.width / 2 * s, oy - d->sheet.height / 2 * s,
	                d->sheet.width * s, d->sheet.height * s);
	cairo_stroke(cr);
	double hx, hy;
	plenum_region_half_extent(&d->region, &hx, &hy);
	cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
	if (d->region.shape == PLENUM_REGION_DISC)
		cairo_arc(cr, ox, oy, d->region.radius * s, 0, 2 * M_PI);
	else
		cairo_rectangle(cr, ox - hx * s, oy - hy * s, 2 * hx * s, 2 * hy * s);
	cairo_fill(cr);
	for (size_t k = 0; k < L->plan.npages; k++) {
		const plenum_template_page *pg = &L->plan.pages[k];
		if (pg->kind != PLENUM_PAGE_TILE)
			continue;
		ink(cr, 0);
		cairo_set_line_width(cr, 0.15 * MM);
		cairo_rectangle(cr, ox + pg->x0 * s, oy - pg->y1 * s, (pg->x1 - pg->x0) * s,
		                (pg->y1 - pg->y0) * s);
		cairo_stroke(cr);
		tile_name(name, sizeof name, pg->row, pg->col);
		text(L, cr, ox + (pg->x0 + pg->x1) / 2 * s, oy - (pg->y0 + pg->y1) / 2 * s + FS_TEXT / 2,
		     name, FS_TEXT * 1.2, 1, 1);
	}
}

static void draw_tile_header(const layout *L, cairo_t *cr, size_t page)
{
	const plenum_template_page *pg = &L->plan.pages[page];
	char name[16], b[240], nb[4][24];
	const char *side[4] = {"above", "to the right", "below", "to the left"};
	int dr[4] = {-1, 0, 1, 0}, dc[4] = {0, 1, 0, -1};
	char around[160] = "";
	size_t len = 0;
	tile_name(name, sizeof name, pg->row, pg->col);
	for (int k = 0; k < 4; k++) {
		int r = pg->row + dr[k], c = pg->col + dc[k];
		if (r < 0 || c < 0 || r >= L->plan.rows || c >= L->plan.cols)
			continue;
		tile_name(nb[k], sizeof nb[k], r, c);
		len += (size_t)snprintf(around + len, sizeof around - len, "%s%s %s", len ? ", " : "; ",
		                        nb[k], side[k]);
		if (len >= sizeof around)
			break;
	}
	fmt(b, sizeof b, "Tile %s (row %d of %d, column %d of %d)%s    page %zu of %zu    %s", name,
	    pg->row + 1, L->plan.rows, pg->col + 1, L->plan.cols, around, page + 1, L->plan.npages,
	    L->d->name);
	ink(cr, 0);
	text(L, cr, L->o.margin, L->o.margin + FS_TEXT, b, FS_TEXT, 1, 0);
	text(L, cr, L->o.margin, L->o.margin + FS_TEXT * (1 + LEAD),
	     "Print at 100 % (Actual size). Measure both rulers before drilling.", FS_TEXT, 0, 0);
}

static void draw_page(cairo_t *cr, size_t page, void *payload)
{
	const layout *L = payload;
	const plenum_template_page *pg = &L->plan.pages[page];
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
	if (pg->kind != PLENUM_PAGE_KEY)
		draw_drawing(L, cr, page);
	if (pg->kind == PLENUM_PAGE_TILE)
		draw_tile_header(L, cr, page);
	if (L->have_title && L->title_page == page)
		draw_title(L, cr);
	for (size_t k = 0; k < L->plan.nrulers; k++)
		if (L->plan.rulers[k].page == page)
			draw_ruler(L, cr, &L->plan.rulers[k]);
	for (size_t k = 0; k < L->nlp; k++)
		if (L->lp[k].page == page)
			draw_legend(L, cr, &L->lp[k]);
	if (L->have_map && L->map_page == page)
		draw_map(L, cr);
}

int plenum_template_render(plenum_buf *out, const plenum_design *d,
                           const plenum_template_options *opts)
{
	layout L;
	plenum_buf xml = PLENUM_BUF_INIT;
	double *sizes = NULL;
	char title[PLENUM_NAME_MAX + 40];
	int rc = make_layout(&L, d, opts);
	if (rc < 0)
		goto done;
	fmt(title, sizeof title, "%s: drilling template", d->name[0] ? d->name : "design");
	plenum_render_meta meta = {title, "plenum " PLENUM_VERSION, L.iso_date[0] ? L.iso_date : NULL,
	                           L.pdf_date[0] ? L.pdf_date : NULL, NULL, 0};
	switch (L.o.format) {
	case PLENUM_TEMPLATE_PDF:
		sizes = malloc(2 * L.plan.npages * sizeof *sizes);
		if (!sizes) {
			rc = oom();
			goto done;
		}
		for (size_t k = 0; k < L.plan.npages; k++) {
			sizes[2 * k] = L.plan.pages[k].width;
			sizes[2 * k + 1] = L.plan.pages[k].height;
		}
		rc = plenum_render_pdf(out, L.plan.npages, sizes, &meta, draw_page, &L);
		break;
	case PLENUM_TEMPLATE_SVG:
		if ((rc = plenum_design_write_xml(d, &xml)) < 0)
			goto done;
		meta.design_xml = xml.data;
		meta.design_xml_len = xml.len;
		L.text_paths = 1;
		rc = plenum_render_svg(out, L.plan.pages[0].width, L.plan.pages[0].height, &meta, draw_page, &L);
		break;
	case PLENUM_TEMPLATE_PNG:
		rc = plenum_render_png(out, L.plan.pages[0].width, L.plan.pages[0].height, L.o.dpi, &meta,
		                       draw_page, &L);
		break;
	}
done:
	free(sizes);
	plenum_buf_free(&xml);
	layout_free(&L);
	return rc < 0 ? rc : 0;
}

int plenum_template_write(const char *path, const plenum_design *d,
                          const plenum_template_options *opts)
{
	plenum_buf b = PLENUM_BUF_INIT;
	int rc = plenum_template_render(&b, d, opts);
	if (rc >= 0)
		rc = plenum_write_file_atomic(path, b.data, b.len);
	plenum_buf_free(&b);
	return rc;
}
