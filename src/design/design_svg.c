/* src/design/design_svg.c: hole layouts drawn in SVG, read as SVG 1.1 draws them
 * (coordinate systems, viewBox and preserveAspectRatio: SVG 1.1 chapter 7;
 * Inkscape's circles as sodipodi:type="arc"), and templates written by
 * `plenum template`, whose <metadata> carries the design they were drawn from. */
#define _GNU_SOURCE /* strtod_l */
#include <ctype.h>
#include <limits.h>
#include <stdint.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <libxml/parser.h>
#include <libxml/SAX2.h>
#include <libxml/tree.h>
#include "plenum/common.h"
#include "plenum/design_io.h"
#include "plenum/drill.h"
#include "plenum/units.h"
#include "util/xml_internal.h"
#include "util/common_internal.h"

#define SVG_NS "http://www.w3.org/2000/svg"
#define SODIPODI_NS "http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd"
#define INKSCAPE_NS "http://www.inkscape.org/namespaces/inkscape"
#define XLINK_NS "http://www.w3.org/1999/xlink"

#define PI 3.14159265358979323846
#define PX_M (0.0254 / 96) /* CSS: 96 px to the inch */
/* A circle whose drawn axes differ by more than this is an ellipse, not a
 * hole: far below any drill's tolerance, far above rounding in the file. */
#define ROUND_TOL_M (0.0001 * PLENUM_INCH)
#define ABSURD_M 1e3         /* a coordinate farther than this is refused */
#define USE_DEPTH_MAX 32     /* clones of clones followed at most this deep */
#define ID_NUMBER_MAX 999999999 /* larger trailing numbers are not taken as ids */

/* x' = a x + c y + e, y' = b x + d y + f, as SVG's matrix(a b c d e f). */
typedef struct {
	double a, b, c, d, e, f;
} mat;

static const mat IDENTITY = {1, 0, 0, 1, 0, 0};

/* m after n: the matrix of applying n first, then m. */
static mat mat_mul(mat m, mat n)
{
	return (mat){m.a * n.a + m.c * n.b, m.b * n.a + m.d * n.b,
	             m.a * n.c + m.c * n.d, m.b * n.c + m.d * n.d,
	             m.a * n.e + m.c * n.f + m.e, m.b * n.e + m.d * n.f + m.f};
}

static void mat_apply(mat m, double x, double y, double *ox, double *oy)
{
	*ox = m.a * x + m.c * y + m.e;
	*oy = m.b * x + m.d * y + m.f;
}

/* Singular values s1 >= s2 of the linear part: a unit circle becomes an
 * ellipse with these semi-axes (Blinn's closed form for 2x2 matrices). */
static void mat_axes(mat m, double *s1, double *s2)
{
	double e = (m.a + m.d) / 2, f = (m.a - m.d) / 2;
	double g = (m.b + m.c) / 2, h = (m.b - m.c) / 2;
	double q = hypot(e, h), r = hypot(f, g);
	*s1 = q + r;
	*s2 = fabs(q - r);
}

/* Is the linear part a rotation (or reflection) and a uniform scale? */
static int mat_similar(mat m)
{
	double s1, s2;
	mat_axes(m, &s1, &s2);
	return s1 - s2 <= 1e-9 * s1;
}

/* ---- the reader ---- */

typedef struct {
	double px, py;     /* m, centre in page coordinates (y down) */
	int drill;
	int id;            /* assigned after the walk */
	xmlNodePtr node;
	double dia;        /* m, as drawn */
	int meta;          /* 1: it draws the hole of the same id in <metadata> */
} found_hole;

typedef struct {
	const char *id;
	xmlNodePtr node;
	int state; /* clone scan: 0 not yet, 1 in progress, 2 no holes, 3 holes */
} id_entry;

typedef struct {
	const char *file;
	const plenum_load_options *opts;
	double page_w, page_h; /* m, the root's width and height */
	found_hole *holes;
	size_t nholes, cap;
	xmlNodePtr sheet;      /* the "sheet" rectangle, or NULL */
	double sheet_cx, sheet_cy, sheet_w, sheet_h; /* m, page coordinates */
	id_entry *ids;         /* every element with an id, sorted by id */
	size_t nids, ids_cap;
	size_t warned[3];      /* warnings given of each repeated kind */
	size_t arcs_open;      /* partial arcs skipped */
} svg_reader;

typedef struct {
	mat ctm;                   /* user units of the element -> page metres */
	xmlNodePtr display_none;   /* outermost ancestor with display:none */
	xmlNodePtr vis_hidden;     /* ancestor whose visibility:hidden is in force */
	xmlNodePtr distorted;      /* innermost ancestor whose transform is not similar */
	xmlNodePtr in_switch;      /* enclosing <switch> */
	int depth;
} walk_state;

static int is_svg(xmlNodePtr n, const char *name)
{
	return n && n->type == XML_ELEMENT_NODE && n->ns && n->ns->href &&
	       !strcmp((const char *)n->ns->href, SVG_NS) &&
	       (!name || !strcmp((const char *)n->name, name));
}

/* The line where the element's start tag begins (kept in _private while
 * parsing; libxml2's own line is where the tag ends, and Inkscape spreads a
 * tag over many lines). */
static long line_of(xmlNodePtr n)
{
	if (!n)
		return 0;
	if (n->type == XML_ELEMENT_NODE && n->_private)
		return (long)(intptr_t)n->_private;
	return xmlGetLineNo(n);
}

static void start_element(void *ctx, const xmlChar *localname, const xmlChar *prefix,
                          const xmlChar *uri, int nb_namespaces, const xmlChar **namespaces,
                          int nb_attributes, int nb_defaulted, const xmlChar **attributes)
{
	xmlParserCtxtPtr ctxt = ctx;
	xmlSAX2StartElementNs(ctx, localname, prefix, uri, nb_namespaces, namespaces, nb_attributes,
	                      nb_defaulted, attributes);
	xmlNodePtr n = ctxt->node;
	xmlParserInputPtr in = ctxt->input;
	if (!n || n->type != XML_ELEMENT_NODE || !in || !in->cur || !in->base)
		return;
	/* Back from the end of the tag to its '<', which cannot occur inside
	 * an attribute value; the tag is still in the parser's buffer. */
	long line = in->line;
	const xmlChar *p = in->cur;
	while (p > in->base && *--p != '<')
		if (*p == '\n')
			line--;
	if (*p == '<' && line > 0 && line < LONG_MAX)
		n->_private = (void *)(intptr_t)line;
}

/* An attribute's value, with its namespace (NULL for none); caller frees. */
static char *attr(xmlNodePtr n, const char *name, const char *ns)
{
	return (char *)(ns ? xmlGetNsProp(n, (const xmlChar *)name, (const xmlChar *)ns)
	                   : xmlGetNoNsProp(n, (const xmlChar *)name));
}

/* Copies s for a message: printable ASCII, at most n - 1 bytes. */
static void clean(char *out, size_t n, const char *s)
{
	size_t o = 0;
	for (; s && *s && o + 1 < n; s++)
		out[o++] = (*s >= 0x20 && *s < 0x7f && *s != '"') ? *s : '?';
	out[o] = '\0';
}

/* "<circle id="hole-7">", or "<circle>" when it has no id. */
static const char *describe(char *buf, size_t n, xmlNodePtr node)
{
	char *id = attr(node, "id", NULL);
	char idc[64];
	clean(idc, sizeof idc, id);
	if (id)
		snprintf(buf, n, "<%s id=\"%s\">", (const char *)node->name, idc);
	else
		snprintf(buf, n, "<%s>", (const char *)node->name);
	xmlFree(id);
	return buf;
}

static int is_layer(xmlNodePtr n)
{
	char *mode = attr(n, "groupmode", INKSCAPE_NS);
	int yes = mode && !strcmp(mode, "layer");
	xmlFree(mode);
	return yes;
}

/* "layer 'Holes' (<g id="layer1"> at line 12)" or "<g id="g5"> at line 12". */
static const char *describe_at(char *buf, size_t n, xmlNodePtr node)
{
	char what[128];
	describe(what, sizeof what, node);
	if (is_layer(node)) {
		char *label = attr(node, "label", INKSCAPE_NS);
		char lc[64];
		clean(lc, sizeof lc, label);
		snprintf(buf, n, "layer '%s' (%s at line %ld)", label ? lc : "", what, line_of(node));
		xmlFree(label);
	} else {
		snprintf(buf, n, "%s at line %ld", what, line_of(node));
	}
	return buf;
}

static int fail(const svg_reader *r, xmlNodePtr node, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

static int fail(const svg_reader *r, xmlNodePtr node, const char *fmt, ...)
{
	char what[128], msg[1024];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	return plenum_error(PLENUM_EINPUT, "%s:%ld: %s: %s", r->file, line_of(node),
	                    describe(what, sizeof what, node), msg);
}

static void warn(const svg_reader *r, xmlNodePtr node, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

/* Warnings that can repeat once per element are given this many times,
 * then counted in one summary line. */
#define WARN_REPEAT 20
enum { WARN_ARC, WARN_ID, WARN_ADDED };
static const char *const repeat_what[] = {"part arcs skipped", "holes whose numbers were taken",
                                          "circles added over the template"};

static int warn_more(svg_reader *r, int kind)
{
	return r->warned[kind]++ < WARN_REPEAT;
}

static void warn(const svg_reader *r, xmlNodePtr node, const char *fmt, ...)
{
	if (!r->opts || !r->opts->warn)
		return;
	char what[128], msg[1024], line[1400];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	if (node)
		snprintf(line, sizeof line, "%s:%ld: %s: %s", r->file, line_of(node),
		         describe(what, sizeof what, node), msg);
	else
		snprintf(line, sizeof line, "%s: %s", r->file, msg);
	r->opts->warn(line, r->opts->payload);
}

/* ---- numbers, lengths and lists in SVG's grammar ---- */

static int is_wsp(char c)
{
	return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f';
}

static void skip_wsp(const char **p)
{
	while (is_wsp(**p))
		(*p)++;
}

/* comma-wsp: wsp* (',' wsp*)? */
static void skip_comma_wsp(const char **p)
{
	skip_wsp(p);
	if (**p == ',') {
		(*p)++;
		skip_wsp(p);
	}
}

/* Reads an SVG number at *p: [+-]? (digits (. digits?)? | . digits)
 * ([eE] [+-]? digits)?, so that "1-2" is 1 then -2, ".5.5" is .5 then .5 and
 * "1em" is 1 then "em".  Returns 1 and advances *p, 0 if there is no number
 * there, -1 if it is out of range. */
static int scan_number(const char **p, double *out)
{
	const char *s = *p;
	size_t i = plenum_number_lexeme_(s);
	if (!i)
		return 0;
	char tmp[128];
	if (i >= sizeof tmp)
		return -1;
	memcpy(tmp, s, i);
	tmp[i] = '\0';
	double v = strtod_l(tmp, NULL, plenum_c_locale());
	if (!isfinite(v))
		return -1;
	*out = v;
	*p = s + i;
	return 1;
}

/* Reads up to max numbers separated by comma-wsp into v; *n gets the count.
 * Stops at the first thing that is not a number.  Returns -1 on a number out
 * of range or more than max numbers. */
static int scan_list(const char **p, double *v, int max, int *n)
{
	*n = 0;
	skip_wsp(p);
	for (;;) {
		double x;
		int got = scan_number(p, &x);
		if (got < 0)
			return -1;
		if (got == 0)
			return 0;
		if (*n == max)
			return -1;
		v[(*n)++] = x;
		const char *q = *p;
		skip_comma_wsp(&q);
		/* a comma must be followed by a number */
		*p = q;
	}
}

typedef struct {
	const char *name;
	double m; /* metres per unit */
} unit_def;

static const unit_def units[] = {
	{"", PX_M}, {"px", PX_M}, {"mm", 0.001}, {"cm", 0.01}, {"in", PLENUM_INCH},
	{"pt", PLENUM_INCH / 72}, {"pc", PLENUM_INCH / 6}, {"q", 0.00025},
};

static const char *const relative_units[] = {"%", "em", "ex", "rem", "ch", "vw", "vh", "vmin",
                                             "vmax"};

/* Reads text as a length: a number and an optional absolute unit; *m gets
 * metres and *px user units (px), at 96 px to the inch.  Returns 0, or sets
 * why (a phrase) and returns -1. */
static int parse_length(const char *text, double *m, double *px, const char **why)
{
	const char *p = text;
	double v;
	skip_wsp(&p);
	int got = scan_number(&p, &v);
	if (got <= 0) {
		*why = got < 0 ? "is out of range" : "is not a number";
		return -1;
	}
	const char *u = p;
	size_t ul = 0;
	while (u[ul] && !is_wsp(u[ul]))
		ul++;
	const char *rest = u + ul;
	skip_wsp(&rest);
	if (*rest) {
		*why = "has text after the length";
		return -1;
	}
	for (size_t k = 0; k < sizeof relative_units / sizeof *relative_units; k++) {
		if (strlen(relative_units[k]) == ul && !strncasecmp(u, relative_units[k], ul)) {
			*why = "is in a relative unit (%, em, ex ...), which has no fixed size: "
			       "use mm, cm, in, pt, pc or px";
			return -1;
		}
	}
	for (size_t k = 0; k < sizeof units / sizeof *units; k++) {
		if (strlen(units[k].name) == ul && !strncasecmp(u, units[k].name, ul)) {
			*m = v * units[k].m;
			*px = k < 2 ? v : v * (units[k].m / PX_M);
			return 0;
		}
	}
	*why = "has an unknown unit: use mm, cm, in, pt, pc or px (or none, for user units)";
	return -1;
}

/* A length attribute in user units (a unit converts at 96 px to the inch);
 * def when absent.  Returns 0 or an error naming the element. */
static int attr_length(const svg_reader *r, xmlNodePtr n, const char *name, double def,
                       double *out, int *present)
{
	char *v = attr(n, name, NULL);
	if (present)
		*present = v != NULL;
	if (!v) {
		*out = def;
		return 0;
	}
	double m;
	const char *why = NULL;
	int rc = parse_length(v, &m, out, &why);
	char vc[64];
	clean(vc, sizeof vc, v);
	xmlFree(v);
	if (rc < 0)
		return fail(r, n, "%s=\"%s\" %s", name, vc, why);
	return 0;
}

/* A plain number in a namespace (Inkscape's sodipodi:cx ...). */
static int attr_number(const svg_reader *r, xmlNodePtr n, const char *name, const char *ns,
                       double *out, int *present)
{
	char *v = attr(n, name, ns);
	*present = v != NULL;
	if (!v)
		return 0;
	const char *p = v;
	skip_wsp(&p);
	int got = scan_number(&p, out);
	skip_wsp(&p);
	char vc[64];
	clean(vc, sizeof vc, v);
	int bad = got <= 0 || *p;
	xmlFree(v);
	if (bad)
		return fail(r, n, "%s=\"%s\" is not a number", name, vc);
	return 0;
}

/* ---- transforms ---- */

/* Parses an SVG transform list (matrix, translate, scale, rotate with or
 * without centre, skewX, skewY; separated by commas or spaces). */
static int parse_transform(const svg_reader *r, xmlNodePtr n, const char *text, mat *out)
{
	const char *p = text;
	mat m = IDENTITY;
	char tc[80];
	clean(tc, sizeof tc, text);
	for (;;) {
		skip_wsp(&p);
		while (*p == ',' || is_wsp(*p))
			p++;
		if (!*p)
			break;
		const char *name = p;
		while (isalpha((unsigned char)*p))
			p++;
		size_t nl = (size_t)(p - name);
		skip_wsp(&p);
		if (!nl || *p != '(')
			return fail(r, n, "transform=\"%s\" is not an SVG transform list", tc);
		p++;
		double v[8];
		int k;
		if (scan_list(&p, v, 7, &k) < 0)
			return fail(r, n, "transform=\"%s\": a number is out of range or too many numbers",
			            tc);
		skip_wsp(&p);
		if (*p != ')')
			return fail(r, n, "transform=\"%s\" is not an SVG transform list", tc);
		p++;
		mat t = IDENTITY;
		int ok = 0;
#define IS(s) (nl == strlen(s) && !strncmp(name, s, nl))
		if (IS("matrix") && k == 6) {
			t = (mat){v[0], v[1], v[2], v[3], v[4], v[5]};
			ok = 1;
		} else if (IS("translate") && (k == 1 || k == 2)) {
			t.e = v[0];
			t.f = k == 2 ? v[1] : 0;
			ok = 1;
		} else if (IS("scale") && (k == 1 || k == 2)) {
			t.a = v[0];
			t.d = k == 2 ? v[1] : v[0];
			ok = 1;
		} else if (IS("rotate") && (k == 1 || k == 3)) {
			double a = v[0] * PI / 180, c = cos(a), s = sin(a);
			/* exact quarter turns, so that rotate(90) moves nothing off axis */
			if (fmod(v[0], 90) == 0) {
				long q = ((long)fmod(v[0] / 90, 4) + 4) % 4;
				c = q == 0 ? 1 : q == 2 ? -1 : 0;
				s = q == 1 ? 1 : q == 3 ? -1 : 0;
			}
			t = (mat){c, s, -s, c, 0, 0};
			if (k == 3) /* translate(cx, cy) rotate(a) translate(-cx, -cy) */
				t = mat_mul((mat){1, 0, 0, 1, v[1], v[2]},
				            mat_mul(t, (mat){1, 0, 0, 1, -v[1], -v[2]}));
			ok = 1;
		} else if (IS("skewX") && k == 1) {
			t.c = tan(v[0] * PI / 180);
			ok = 1;
		} else if (IS("skewY") && k == 1) {
			t.b = tan(v[0] * PI / 180);
			ok = 1;
		}
#undef IS
		if (!ok)
			return fail(r, n,
			            "transform=\"%s\": '%.*s' with %d numbers is not an SVG transform "
			            "(matrix(a b c d e f), translate(x [y]), scale(x [y]), rotate(a [cx cy]), "
			            "skewX(a), skewY(a))",
			            tc, (int)(nl > 20 ? 20 : nl), name, k);
		m = mat_mul(m, t);
	}
	if (!isfinite(m.a) || !isfinite(m.b) || !isfinite(m.c) || !isfinite(m.d) ||
	    !isfinite(m.e) || !isfinite(m.f))
		return fail(r, n, "transform=\"%s\" is out of range", tc);
	*out = m;
	return 0;
}

/* ---- style: display, visibility and what plenum refuses in CSS ---- */

typedef struct {
	char display[24];
	char visibility[24];
	char refused[24]; /* first CSS property plenum does not read, or "" */
} style_info;

static void copy_value(char *out, size_t n, const char *s, size_t len)
{
	while (len && is_wsp(*s))
		s++, len--;
	while (len && is_wsp(s[len - 1]))
		len--;
	/* "none !important" counts as "none" */
	const char *bang = memchr(s, '!', len);
	if (bang) {
		len = (size_t)(bang - s);
		while (len && is_wsp(s[len - 1]))
			len--;
	}
	size_t o = 0;
	for (size_t i = 0; i < len && o + 1 < n; i++)
		out[o++] = (char)tolower((unsigned char)s[i]);
	out[o] = '\0';
}

static int in_list(const char *name, size_t len, const char *const *list)
{
	for (; *list; list++)
		if (strlen(*list) == len && !strncasecmp(name, *list, len))
			return 1;
	return 0;
}

static const char *const css_transform_props[] = {"transform", "transform-origin",
                                                  "transform-box", NULL};

/* Reads display and visibility from the presentation attributes and the
 * style attribute (which wins), and notes the first style property in
 * refuse (or a CSS transform). */
static void read_style(xmlNodePtr n, const char *const *refuse, style_info *s)
{
	memset(s, 0, sizeof *s);
	char *v;
	if ((v = attr(n, "display", NULL))) {
		copy_value(s->display, sizeof s->display, v, strlen(v));
		xmlFree(v);
	}
	if ((v = attr(n, "visibility", NULL))) {
		copy_value(s->visibility, sizeof s->visibility, v, strlen(v));
		xmlFree(v);
	}
	if ((v = attr(n, "transform-origin", NULL))) {
		snprintf(s->refused, sizeof s->refused, "transform-origin");
		xmlFree(v);
	}
	char *st = attr(n, "style", NULL);
	if (!st)
		return;
	/* CSS comments out first */
	for (char *c = strstr(st, "/*"); c; c = strstr(c, "/*")) {
		char *e = strstr(c + 2, "*/");
		size_t len = e ? (size_t)(e + 2 - c) : strlen(c);
		memset(c, ' ', len);
	}
	for (char *decl = st; decl && *decl;) {
		char *semi = strchr(decl, ';');
		size_t dl = semi ? (size_t)(semi - decl) : strlen(decl);
		char *colon = memchr(decl, ':', dl);
		if (colon) {
			char *name = decl;
			size_t nl = (size_t)(colon - decl);
			while (nl && is_wsp(*name))
				name++, nl--;
			while (nl && is_wsp(name[nl - 1]))
				nl--;
			const char *val = colon + 1;
			size_t vl = dl - (size_t)(colon + 1 - decl);
			if (nl == 7 && !strncasecmp(name, "display", 7))
				copy_value(s->display, sizeof s->display, val, vl);
			else if (nl == 10 && !strncasecmp(name, "visibility", 10))
				copy_value(s->visibility, sizeof s->visibility, val, vl);
			else if (!s->refused[0] &&
			         (in_list(name, nl, css_transform_props) || (refuse && in_list(name, nl, refuse))))
				copy_value(s->refused, sizeof s->refused, name, nl);
		}
		decl = semi ? semi + 1 : NULL;
	}
	xmlFree(st);
}

/* Refuses a CSS transform or CSS geometry on an element plenum reads. */
static int check_style(const svg_reader *r, xmlNodePtr n, const style_info *s)
{
	if (!s->refused[0])
		return 0;
	if (!strncmp(s->refused, "transform", 9))
		return fail(r, n,
		            "a CSS '%s' is refused: plenum reads transforms only from the transform "
		            "attribute; write it there (as Inkscape does) or remove it",
		            s->refused);
	return fail(r, n,
	            "its style sets the geometry property '%s', which plenum does not read: "
	            "give it as the %s attribute instead",
	            s->refused, s->refused);
}

/* Property names a stylesheet may not set: they could move, resize or hide
 * holes where plenum would not see it. */
static const char *const sheet_refused[] = {"transform", "transform-origin", "transform-box",
                                            "display", "visibility", "cx", "cy", "r", "rx",
                                            "ry", "x", "y", "width", "height", NULL};

static int check_stylesheet(const svg_reader *r, xmlNodePtr n)
{
	char *text = (char *)xmlNodeGetContent(n);
	if (!text)
		return 0;
	int rc = 0;
	for (char *c = strstr(text, "/*"); c; c = strstr(c, "/*")) {
		char *e = strstr(c + 2, "*/");
		size_t len = e ? (size_t)(e + 2 - c) : strlen(c);
		memset(c, ' ', len);
	}
	for (char *p = text; *p && rc == 0; p++) {
		if (*p != '{' && *p != ';')
			continue;
		char *q = p + 1;
		while (is_wsp(*q))
			q++;
		char *name = q;
		while (isalnum((unsigned char)*q) || *q == '-' || *q == '_')
			q++;
		size_t nl = (size_t)(q - name);
		while (is_wsp(*q))
			q++;
		if (nl && *q == ':' && in_list(name, nl, sheet_refused))
			rc = fail(r, n,
			          "this stylesheet sets '%.*s', which could move, resize or hide holes "
			          "where plenum does not look: plenum reads only attributes and style "
			          "attributes; remove the rule or move it onto the elements",
			          (int)nl, name);
	}
	xmlFree(text);
	return rc;
}

/* Every <style> in the document, wherever it is. */
static int check_stylesheets(const svg_reader *r, xmlNodePtr n)
{
	for (xmlNodePtr c = n; c; c = c->next) {
		if (c->type != XML_ELEMENT_NODE)
			continue;
		int rc = is_svg(c, "style") ? check_stylesheet(r, c)
		                            : c->children ? check_stylesheets(r, c->children) : 0;
		if (rc < 0)
			return rc;
	}
	return 0;
}

/* ---- clones ---- */

static int id_cmp(const void *pa, const void *pb)
{
	const id_entry *a = pa, *b = pb;
	return strcmp(a->id, b->id);
}

static int collect_ids(svg_reader *r, xmlNodePtr n)
{
	for (xmlNodePtr c = n; c; c = c->next) {
		if (c->type != XML_ELEMENT_NODE)
			continue;
		for (xmlAttrPtr a = c->properties; a; a = a->next) {
			if (a->ns || strcmp((const char *)a->name, "id") || !a->children ||
			    a->children->type != XML_TEXT_NODE || !a->children->content)
				continue;
			if (r->nids == r->ids_cap) {
				size_t cap = r->ids_cap ? 2 * r->ids_cap : 256;
				id_entry *p = realloc(r->ids, cap * sizeof *p);
				if (!p)
					return plenum_error(PLENUM_ENOMEM, "out of memory");
				r->ids = p;
				r->ids_cap = cap;
			}
			r->ids[r->nids++] = (id_entry){(const char *)a->children->content, c, 0};
		}
		if (c->children && collect_ids(r, c->children) < 0)
			return PLENUM_ENOMEM;
	}
	return 0;
}

static id_entry *find_id(svg_reader *r, const char *id)
{
	id_entry key = {id, NULL, 0};
	return r->nids ? bsearch(&key, r->ids, r->nids, sizeof *r->ids, id_cmp) : NULL;
}

static int is_arc(xmlNodePtr n)
{
	if (!is_svg(n, "path"))
		return 0;
	char *t = attr(n, "type", SODIPODI_NS);
	int yes = t && !strcmp(t, "arc");
	xmlFree(t);
	return yes;
}

static int is_hole_shape(xmlNodePtr n)
{
	return is_svg(n, "circle") || is_svg(n, "ellipse") || is_arc(n);
}

/* The href of a <use>: SVG 2's plain href, else xlink:href. */
static char *use_href(xmlNodePtr n)
{
	char *h = attr(n, "href", NULL);
	return h ? h : attr(n, "href", XLINK_NS);
}

static int clone_holds_holes(svg_reader *r, xmlNodePtr use, int depth, int *holds);

/* Does the subtree of n hold a hole shape, directly or through clones? */
static int subtree_holds_holes(svg_reader *r, xmlNodePtr n, int depth, int *holds)
{
	if (is_hole_shape(n)) {
		*holds = 1;
		return 0;
	}
	if (is_svg(n, "use"))
		return clone_holds_holes(r, n, depth + 1, holds);
	for (xmlNodePtr c = n->children; c && !*holds; c = c->next) {
		if (c->type != XML_ELEMENT_NODE)
			continue;
		int rc = subtree_holds_holes(r, c, depth, holds);
		if (rc < 0)
			return rc;
	}
	return 0;
}

static int clone_holds_holes(svg_reader *r, xmlNodePtr use, int depth, int *holds)
{
	if (depth > USE_DEPTH_MAX)
		return fail(r, use, "clones of clones nest more than %d deep", USE_DEPTH_MAX);
	char *href = use_href(use);
	if (!href)
		return 0;
	int rc = 0;
	if (href[0] != '#') {
		char hc[64];
		clean(hc, sizeof hc, href);
		rc = fail(r, use, "clones '%s' from another file, which plenum never reads: "
		                  "unlink the clone (Inkscape: Edit > Clone > Unlink Clone)", hc);
		goto done;
	}
	id_entry *e = find_id(r, href + 1);
	if (!e || e->state == 1 || e->state == 2)
		goto done; /* nothing, a loop (which draws nothing) or known to hold no holes */
	if (e->state == 3) {
		*holds = 1;
		goto done;
	}
	e->state = 1;
	int h = 0;
	rc = subtree_holds_holes(r, e->node, depth, &h);
	e->state = h ? 3 : 2;
	if (h)
		*holds = 1;
done:
	xmlFree(href);
	return rc;
}

/* ---- viewports ---- */

/* The viewBox transform of SVG 1.1 section 7.8 for a viewport of w x h. */
static int viewbox_transform(const svg_reader *r, xmlNodePtr n, double w, double h, mat *out,
                             int *uniform)
{
	char *vb = attr(n, "viewBox", NULL);
	*uniform = 1;
	if (!vb) {
		*out = IDENTITY;
		return 0;
	}
	const char *p = vb;
	double v[5];
	int k;
	int rc = scan_list(&p, v, 4, &k);
	skip_wsp(&p);
	int bad = rc < 0 || k != 4 || *p;
	char vc[80];
	clean(vc, sizeof vc, vb);
	xmlFree(vb);
	if (bad)
		return fail(r, n, "viewBox=\"%s\" is not four numbers (min-x min-y width height)", vc);
	if (!(v[2] > 0) || !(v[3] > 0))
		return fail(r, n, "viewBox=\"%s\" must have a positive width and height", vc);
	/* preserveAspectRatio: [defer] <align> [meet | slice] */
	char *par = attr(n, "preserveAspectRatio", NULL);
	int none = 0, ax = 1, ay = 1, slice = 0;
	if (par) {
		char buf[64], pc[64];
		clean(buf, sizeof buf, par);
		clean(pc, sizeof pc, par);
		xmlFree(par);
		char *save = NULL, *tok = strtok_r(buf, " \t\r\n", &save);
		if (tok && !strcmp(tok, "defer"))
			tok = strtok_r(NULL, " \t\r\n", &save);
		int wrong = !tok;
		if (tok && !strcmp(tok, "none")) {
			none = 1;
		} else if (tok && strlen(tok) == 8 && tok[0] == 'x' && tok[4] == 'Y') {
			static const char *const al[] = {"Min", "Mid", "Max"};
			ax = ay = -1;
			for (int i = 0; i < 3; i++) {
				if (!strncmp(tok + 1, al[i], 3))
					ax = i;
				if (!strncmp(tok + 5, al[i], 3))
					ay = i;
			}
			wrong = ax < 0 || ay < 0;
		} else {
			wrong = 1;
		}
		tok = wrong ? NULL : strtok_r(NULL, " \t\r\n", &save);
		if (tok && !strcmp(tok, "slice"))
			slice = 1;
		else if (tok && strcmp(tok, "meet"))
			wrong = 1;
		if (!wrong && tok && strtok_r(NULL, " \t\r\n", &save))
			wrong = 1;
		if (wrong)
			return fail(r, n, "preserveAspectRatio=\"%s\" is not understood", pc);
	}
	double sx = w / v[2], sy = h / v[3];
	if (!none) {
		double s = slice ? fmax(sx, sy) : fmin(sx, sy);
		if (fabs(sx - sy) > 1e-9 * s)
			*uniform = 0;
		sx = sy = s;
	} else if (fabs(sx - sy) > 1e-9 * fmax(sx, sy)) {
		*uniform = 0;
	}
	double tx = -v[0] * sx, ty = -v[1] * sy;
	if (!none) {
		tx += ax * (w - v[2] * sx) / 2;
		ty += ay * (h - v[3] * sy) / 2;
	}
	*out = (mat){sx, 0, 0, sy, tx, ty};
	return 0;
}

/* ---- the walk over what is drawn ---- */

static const char *const circle_geometry[] = {"cx", "cy", "r", NULL};
static const char *const ellipse_geometry[] = {"cx", "cy", "rx", "ry", NULL};
static const char *const box_geometry[] = {"x", "y", "width", "height", NULL};

static const char *hidden_reason(xmlNodePtr n)
{
	style_info s;
	read_style(n, NULL, &s);
	if (!strcmp(s.display, "none"))
		return "display:none";
	if (!strcmp(s.visibility, "collapse"))
		return "visibility:collapse";
	return "visibility:hidden";
}

static int add_found(svg_reader *r, xmlNodePtr n, double px, double py, int drill, double dia)
{
	if (r->nholes >= PLENUM_HOLES_MAX)
		return fail(r, n, "more than %d holes", PLENUM_HOLES_MAX);
	if (r->nholes == r->cap) {
		size_t cap = r->cap ? r->cap * 2 : 32;
		found_hole *h = realloc(r->holes, cap * sizeof *h);
		if (!h)
			return plenum_error(PLENUM_ENOMEM, "out of memory");
		r->holes = h;
		r->cap = cap;
	}
	r->holes[r->nholes++] = (found_hole){px, py, drill, 0, n, dia, 0};
	return 0;
}

/* A hole drawn at (cx, cy) with radii rx, ry in the element's user units. */
static int take_hole(svg_reader *r, xmlNodePtr n, const walk_state *st, double cx, double cy,
                     double rx, double ry)
{
	xmlNodePtr hid = st->display_none ? st->display_none : st->vis_hidden;
	if (hid) {
		if (hid == n)
			return fail(r, n, "this hole is hidden (%s): show it or delete it", hidden_reason(n));
		char what[128];
		describe(what, sizeof what, hid);
		if (is_layer(hid)) {
			char *label = attr(hid, "label", INKSCAPE_NS);
			char lc[64];
			clean(lc, sizeof lc, label);
			xmlFree(label);
			return fail(r, n,
			            "a hole inside the hidden layer '%s' (%s at line %ld, %s): show the "
			            "layer or delete the holes in it",
			            lc, what, line_of(hid), hidden_reason(hid));
		}
		return fail(r, n,
		            "a hole inside the hidden %s (line %ld, %s): show it or delete the holes in it",
		            what, line_of(hid), hidden_reason(hid));
	}
	if (st->in_switch)
		return fail(r, n, "a hole inside <switch> (line %ld), which draws only one of its "
		                  "children depending on the viewer: take it out of the <switch>",
		            line_of(st->in_switch));
	if (!(rx > 0) || !(ry > 0))
		return fail(r, n, "a hole needs a positive radius");
	mat shape = mat_mul(st->ctm, (mat){rx, 0, 0, ry, 0, 0});
	double s1, s2, c1, c2;
	mat_axes(shape, &s1, &s2);
	mat_axes(st->ctm, &c1, &c2);
	if (2 * (s1 - s2) > ROUND_TOL_M) {
		/* its own radii, or the transforms above it? */
		if (2 * (c1 - c2) * fmax(rx, ry) <= ROUND_TOL_M)
			return fail(r, n,
			            "an ellipse (rx %g, ry %g), not a circle: a hole must be round; "
			            "make rx = ry",
			            rx, ry);
		char by[160] = "";
		if (st->distorted) {
			char w2[140];
			snprintf(by, sizeof by, " (the transform of %s)", describe_at(w2, sizeof w2, st->distorted));
		}
		mat m = st->ctm;
		int skew = fabs(m.a * m.c + m.b * m.d) > 1e-9 * (m.a * m.a + m.b * m.b + m.c * m.c + m.d * m.d);
		return fail(r, n,
		            "this circle is drawn as an ellipse with axes %.3f mm and %.3f mm by a "
		            "%s in its transforms%s: a hole must stay round; remove the %s (Inkscape: "
		            "Object > Transform, or ungroup and redraw the circle)",
		            2 * s1 * 1000, 2 * s2 * 1000, skew ? "skew" : "non-uniform scale", by,
		            skew ? "skew" : "scale");
	}
	double px, py;
	mat_apply(st->ctm, cx, cy, &px, &py);
	if (!isfinite(px) || !isfinite(py) || fabs(px) > ABSURD_M || fabs(py) > ABSURD_M)
		return fail(r, n, "its centre lies absurdly far from the page");
	double dia = 2 * sqrt(s1 * s2);
	if (!(dia > 0))
		return fail(r, n, "its transforms shrink it to nothing");
	/* the drill is chosen once the design, and so its drill list, is known */
	return add_found(r, n, px, py, 0, dia);
}

static int take_sheet(svg_reader *r, xmlNodePtr n, const walk_state *st)
{
	double x, y, w, h;
	int rc;
	if ((rc = attr_length(r, n, "x", 0, &x, NULL)) < 0 ||
	    (rc = attr_length(r, n, "y", 0, &y, NULL)) < 0 ||
	    (rc = attr_length(r, n, "width", 0, &w, NULL)) < 0 ||
	    (rc = attr_length(r, n, "height", 0, &h, NULL)) < 0)
		return rc;
	if (r->sheet)
		return fail(r, n, "a second \"sheet\" rectangle (the first is at line %ld): keep one",
		            line_of(r->sheet));
	if (!(w > 0) || !(h > 0))
		return fail(r, n, "the sheet rectangle needs a positive width and height");
	mat m = st->ctm;
	double cx, cy;
	mat_apply(m, x + w / 2, y + h / 2, &cx, &cy);
	/* its edges must stay parallel to the page's axes */
	double ux = m.a * w, uy = m.b * w, vx = m.c * h, vy = m.d * h;
	double eps = 1e-9 * (hypot(ux, uy) + hypot(vx, vy));
	int straight = (fabs(uy) <= eps && fabs(vx) <= eps) || (fabs(ux) <= eps && fabs(vy) <= eps);
	if (!straight)
		return fail(r, n, "the sheet rectangle is drawn rotated or skewed: plenum's x and y "
		                  "axes follow the page, so its edges must too; remove the rotation");
	if (!isfinite(cx) || !isfinite(cy) || fabs(cx) > ABSURD_M || fabs(cy) > ABSURD_M)
		return fail(r, n, "the sheet rectangle lies absurdly far from the page");
	r->sheet = n;
	r->sheet_cx = cx;
	r->sheet_cy = cy;
	r->sheet_w = fabs(ux) + fabs(vx);
	r->sheet_h = fabs(uy) + fabs(vy);
	return 0;
}

static int is_sheet(xmlNodePtr n)
{
	char *id = attr(n, "id", NULL);
	char *label = attr(n, "label", INKSCAPE_NS);
	int yes = (id && !strcasecmp(id, "sheet")) || (label && !strcasecmp(label, "sheet"));
	xmlFree(id);
	xmlFree(label);
	return yes;
}

/* An Inkscape arc: a hole when it is a full circle (no start/end, or end -
 * start a whole turn, as Inkscape itself decides); a part arc is skipped. */
static int take_arc(svg_reader *r, xmlNodePtr n, const walk_state *st)
{
	double cx = 0, cy = 0, rx = 0, ry = 0, start = 0, end = 0;
	int has_cx, has_cy, has_rx, has_ry, has_start, has_end, rc;
	if ((rc = attr_number(r, n, "cx", SODIPODI_NS, &cx, &has_cx)) < 0 ||
	    (rc = attr_number(r, n, "cy", SODIPODI_NS, &cy, &has_cy)) < 0 ||
	    (rc = attr_number(r, n, "rx", SODIPODI_NS, &rx, &has_rx)) < 0 ||
	    (rc = attr_number(r, n, "ry", SODIPODI_NS, &ry, &has_ry)) < 0 ||
	    (rc = attr_number(r, n, "start", SODIPODI_NS, &start, &has_start)) < 0 ||
	    (rc = attr_number(r, n, "end", SODIPODI_NS, &end, &has_end)) < 0)
		return rc;
	if (!has_cx || !has_cy || !has_rx || !has_ry)
		return fail(r, n, "an Inkscape arc without sodipodi:cx, cy, rx and ry");
	if (has_start && has_end) {
		double ext = fmod(end - start, 2 * PI);
		if (ext < 0)
			ext += 2 * PI;
		if (!(ext < 1e-6 || ext > 2 * PI - 1e-6)) {
			r->arcs_open++;
			if (warn_more(r, WARN_ARC))
					warn(r, n, "a part of a circle (an arc of %.1f deg), not a hole: skipped",
				     ext * 180 / PI);
			return 0;
		}
	}
	return take_hole(r, n, st, cx, cy, rx, ry);
}

static int take_use(svg_reader *r, xmlNodePtr n)
{
	int holds = 0;
	int rc = clone_holds_holes(r, n, 1, &holds);
	if (rc < 0)
		return rc;
	if (holds) {
		char *href = use_href(n);
		char hc[64];
		clean(hc, sizeof hc, href);
		xmlFree(href);
		return fail(r, n,
		            "a clone of '%s', which holds holes: clones are not read as holes; "
		            "unlink it (Inkscape: Edit > Clone > Unlink Clone, Shift+Alt+D)",
		            hc);
	}
	return 0;
}

static int walk(svg_reader *r, xmlNodePtr n, const walk_state *parent, int is_root);

static int walk_children(svg_reader *r, xmlNodePtr n, const walk_state *st)
{
	for (xmlNodePtr c = n->children; c; c = c->next) {
		if (!is_svg(c, NULL))
			continue;
		int rc = walk(r, c, st, 0);
		if (rc < 0)
			return rc;
	}
	return 0;
}

static int walk(svg_reader *r, xmlNodePtr n, const walk_state *parent, int is_root)
{
	const char *name = (const char *)n->name;
	const char *const *geometry = NULL;
	int container = 0, rc;
	if (!strcmp(name, "svg")) {
		container = 1;
		geometry = box_geometry;
	} else if (!strcmp(name, "g") || !strcmp(name, "a") || !strcmp(name, "switch")) {
		container = 1;
	} else if (!strcmp(name, "circle")) {
		geometry = circle_geometry;
	} else if (!strcmp(name, "ellipse")) {
		geometry = ellipse_geometry;
	} else if (!strcmp(name, "rect")) {
		if (!is_sheet(n))
			return 0;
		geometry = box_geometry;
	} else if (!strcmp(name, "path")) {
		if (!is_arc(n))
			return 0;
	} else if (!strcmp(name, "use")) {
		/* only what it clones matters: clones of holes are refused, and the
		 * clone's own style and transform move nothing plenum reads */
		return take_use(r, n);
	} else {
		return 0; /* defs, symbol, text, masks ...: nothing in them is a hole */
	}
	if (parent->depth > 1000)
		return fail(r, n, "nested too deep");
	style_info s;
	read_style(n, geometry, &s);
	if ((rc = check_style(r, n, &s)) < 0)
		return rc;
	walk_state st = *parent;
	st.depth++;
	if (!strcmp(s.display, "none") && !st.display_none)
		st.display_none = n;
	if (!strcmp(s.visibility, "hidden") || !strcmp(s.visibility, "collapse"))
		st.vis_hidden = n;
	else if (!strcmp(s.visibility, "visible"))
		st.vis_hidden = NULL;
	char *tf = attr(n, "transform", NULL);
	if (tf) {
		mat t = IDENTITY;
		if (!strcmp(name, "svg")) {
			xmlFree(tf);
			return fail(r, n, "a transform on an <svg> element is read differently by "
			                  "different programs: put the content in a <g> with the transform");
		}
		rc = parse_transform(r, n, tf, &t);
		xmlFree(tf);
		if (rc < 0)
			return rc;
		st.ctm = mat_mul(st.ctm, t);
		if (!mat_similar(t))
			st.distorted = n;
	}
	if (!strcmp(name, "svg") && !is_root) {
		/* a nested viewport: x, y, width and height in the parent's units */
		double x, y, w, h;
		int has_w, has_h, uniform;
		mat vb;
		if ((rc = attr_length(r, n, "x", 0, &x, NULL)) < 0 ||
		    (rc = attr_length(r, n, "y", 0, &y, NULL)) < 0 ||
		    (rc = attr_length(r, n, "width", 0, &w, &has_w)) < 0 ||
		    (rc = attr_length(r, n, "height", 0, &h, &has_h)) < 0)
			return rc;
		st.ctm = mat_mul(st.ctm, (mat){1, 0, 0, 1, x, y});
		char *vbt = attr(n, "viewBox", NULL);
		int has_vb = vbt != NULL;
		xmlFree(vbt);
		if (has_vb) {
			if (!has_w || !has_h)
				return fail(r, n, "a nested <svg> with a viewBox needs width and height");
			if ((rc = viewbox_transform(r, n, w, h, &vb, &uniform)) < 0)
				return rc;
			st.ctm = mat_mul(st.ctm, vb);
			if (!mat_similar(vb))
				st.distorted = n;
		}
	}
	if (!strcmp(name, "switch"))
		st.in_switch = n;
	if (container)
		return walk_children(r, n, &st);
	if (!strcmp(name, "rect"))
		return take_sheet(r, n, &st);
	if (!strcmp(name, "path"))
		return take_arc(r, n, &st);
	double cx, cy, rx, ry;
	if ((rc = attr_length(r, n, "cx", 0, &cx, NULL)) < 0 ||
	    (rc = attr_length(r, n, "cy", 0, &cy, NULL)) < 0)
		return rc;
	if (!strcmp(name, "circle")) {
		if ((rc = attr_length(r, n, "r", 0, &rx, NULL)) < 0)
			return rc;
		ry = rx;
	} else {
		/* SVG 2: an absent or "auto" radius takes the other's value */
		char *vx = attr(n, "rx", NULL), *vy = attr(n, "ry", NULL);
		int ax = !vx || !strcmp(vx, "auto"), ay = !vy || !strcmp(vy, "auto");
		xmlFree(vx);
		xmlFree(vy);
		rx = ry = 0;
		if (!ax && (rc = attr_length(r, n, "rx", 0, &rx, NULL)) < 0)
			return rc;
		if (!ay && (rc = attr_length(r, n, "ry", 0, &ry, NULL)) < 0)
			return rc;
		if (ax)
			rx = ry;
		if (ay)
			ry = rx;
	}
	return take_hole(r, n, &st, cx, cy, rx, ry);
}

/* ---- the design in a template's <metadata> ---- */

static int is_design(xmlNodePtr n)
{
	return n->type == XML_ELEMENT_NODE && n->ns && n->ns->href &&
	       !strcmp((const char *)n->ns->href, PLENUM_DESIGN_NS) &&
	       !strcmp((const char *)n->name, "design");
}

static int find_design(const svg_reader *r, xmlNodePtr n, int in_metadata, xmlNodePtr *found)
{
	for (xmlNodePtr c = n; c; c = c->next) {
		if (c->type != XML_ELEMENT_NODE)
			continue;
		if (in_metadata && is_design(c)) {
			if (*found)
				return fail(r, c, "a second plenum design in <metadata> (the first is at line "
				                  "%ld): keep one",
				            line_of(*found));
			*found = c;
			continue;
		}
		if (c->children) {
			int rc = find_design(r, c->children, in_metadata || is_svg(c, "metadata"), found);
			if (rc < 0)
				return rc;
		}
	}
	return 0;
}

/* Reads the design element through the XML reader (and so its schema), with
 * blank lines in front so that its messages name the lines of the SVG file. */
static int read_metadata_design(const svg_reader *r, xmlNodePtr design, plenum_design *out)
{
	int rc = 0;
	xmlDocPtr doc = xmlNewDoc((const xmlChar *)"1.0");
	xmlBufferPtr xb = xmlBufferCreate();
	plenum_buf b = PLENUM_BUF_INIT;
	if (!doc || !xb) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	/* the copy declares the namespaces it uses, wherever the SVG declared them */
	xmlNodePtr copy = xmlDocCopyNode(design, doc, 1);
	if (!copy) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	xmlDocSetRootElement(doc, copy);
	if (xmlNodeDump(xb, doc, copy, 0, 0) < 0) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	long line = line_of(design);
	for (long i = 1; i < line && i < 1000000 && rc == 0; i++)
		rc = plenum_buf_append(&b, "\n", 1);
	if (rc == 0)
		rc = plenum_buf_append(&b, xmlBufferContent(xb), (size_t)xmlBufferLength(xb));
	if (rc == 0) {
		plenum_load_options o = PLENUM_LOAD_OPTIONS_INIT;
		rc = plenum_design_parse_xml(out, b.data, b.len, r->file, &o);
	}
done:
	plenum_buf_free(&b);
	if (xb)
		xmlBufferFree(xb);
	if (doc)
		xmlFreeDoc(doc);
	return rc;
}

/* ---- hole ids ---- */

/* The number an id ends in ("7", "hole-7", "circle815"), or 0. */
static int id_number(xmlNodePtr n)
{
	char *id = attr(n, "id", NULL);
	if (!id)
		return 0;
	size_t len = strlen(id), i = len;
	while (i && isdigit((unsigned char)id[i - 1]))
		i--;
	long v = 0;
	for (size_t k = i; k < len && v <= ID_NUMBER_MAX; k++)
		v = v * 10 + (id[k] - '0');
	xmlFree(id);
	return v > ID_NUMBER_MAX ? 0 : (int)v;
}

typedef struct {
	int number;
	size_t index;
} numbered;

static int numbered_cmp(const void *pa, const void *pb)
{
	const numbered *a = pa, *b = pb;
	if (a->number != b->number)
		return a->number < b->number ? -1 : 1;
	return a->index < b->index ? -1 : a->index > b->index;
}

static int int_cmp(const void *pa, const void *pb)
{
	int a = *(const int *)pa, b = *(const int *)pb;
	return a < b ? -1 : a > b;
}

/* Each hole takes the number its id ends in, unless an earlier hole (or a
 * hole of the design in the metadata) has it; the rest follow the largest
 * id, in document order. */
static int assign_ids(svg_reader *r, const plenum_design *taken)
{
	int rc = 0;
	numbered *nums = malloc((r->nholes ? r->nholes : 1) * sizeof *nums);
	int *used = malloc((taken->nholes ? taken->nholes : 1) * sizeof *used);
	/* for a hole whose number went to another: that hole, or none (the
	 * metadata's design has it) */
	size_t *winner = malloc((r->nholes ? r->nholes : 1) * sizeof *winner);
	if (!nums || !used || !winner) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	int top = 0;
	for (size_t i = 0; i < taken->nholes; i++) {
		used[i] = taken->holes[i].id;
		if (used[i] > top)
			top = used[i];
	}
	qsort(used, taken->nholes, sizeof *used, int_cmp);
	size_t nn = 0;
	for (size_t i = 0; i < r->nholes; i++) {
		if (r->holes[i].meta)
			continue; /* it keeps the id of the hole it draws */
		r->holes[i].id = 0;
		int k = id_number(r->holes[i].node);
		if (k > 0)
			nums[nn++] = (numbered){k, i};
	}
	qsort(nums, nn, sizeof *nums, numbered_cmp);
	size_t first = 0;
	for (size_t i = 0; i < nn; i++) {
		winner[nums[i].index] = SIZE_MAX;
		if (i && nums[i].number == nums[i - 1].number) {
			if (r->holes[nums[first].index].id)
				winner[nums[i].index] = nums[first].index;
			continue;
		}
		first = i;
		if (taken->nholes && bsearch(&nums[i].number, used, taken->nholes, sizeof *used, int_cmp))
			continue;
		r->holes[nums[i].index].id = nums[i].number;
		if (nums[i].number > top)
			top = nums[i].number;
	}
	for (size_t i = 0; i < r->nholes; i++) {
		found_hole *h = &r->holes[i];
		if (h->id || h->meta)
			continue;
		h->id = ++top;
		int k = id_number(h->node);
		if (k > 0 && warn_more(r, WARN_ID)) {
			char by[160] = "a hole of the design in <metadata>";
			if (winner[i] != SIZE_MAX)
				describe_at(by, sizeof by, r->holes[winner[i]].node);
			warn(r, h->node, "its number %d is taken by %s: read as hole %d", k, by, h->id);
		}
	}
done:
	free(nums);
	free(used);
	free(winner);
	return rc;
}

/* A circle whose id names a hole of the design in <metadata> (hole-7 for
 * hole 7) and that lies on it, at its drill's diameter, draws that hole,
 * as the circles of `plenum export`'s holes-only SVG do: the design keeps
 * its exact numbers and the circle adds nothing.  A circle anywhere else
 * is a further hole, as on a template. */
#define SAME_PLACE_M 1e-6

/* The drill for a circle's diameter, among the number drills and the
 * design's own list. */
static int snap_found(const svg_reader *r, found_hole *h, const plenum_design *d)
{
	char where[PLENUM_NAME_MAX + 1280], what[128];
	snprintf(where, sizeof where, "%s:%ld: %s", r->file, line_of(h->node),
	         describe(what, sizeof what, h->node));
	plenum_load_options o = PLENUM_LOAD_OPTIONS_INIT;
	if (r->opts)
		o = *r->opts;
	o.base = d;
	return plenum_drill_snap(&h->drill, h->dia, where, &o);
}

typedef struct {
	int id;
	size_t index;
} id_index;

static int id_index_cmp(const void *pa, const void *pb)
{
	const id_index *a = pa, *b = pb;
	if (a->id != b->id)
		return a->id < b->id ? -1 : 1;
	return a->index < b->index ? -1 : a->index > b->index;
}

/* Sorted ids of the metadata's holes, so that a drawing of a million
 * circles over a design of a million holes takes n log n, not n^2. */
static int match_metadata(svg_reader *r, const plenum_design *d, double ox, double oy)
{
	int rc = 0;
	id_index *ids = malloc((d->nholes ? d->nholes : 1) * sizeof *ids);
	unsigned char *drawn = calloc(d->nholes ? d->nholes : 1, 1);
	if (!ids || !drawn) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	for (size_t j = 0; j < d->nholes; j++)
		ids[j] = (id_index){d->holes[j].id, j};
	qsort(ids, d->nholes, sizeof *ids, id_index_cmp);
	for (size_t i = 0; i < r->nholes; i++) {
		found_hole *h = &r->holes[i];
		int k = id_number(h->node);
		if (k <= 0)
			continue;
		/* the first hole of that id, as plenum_design_find_hole finds it */
		size_t lo = 0, hi = d->nholes;
		while (lo < hi) {
			size_t mid = lo + (hi - lo) / 2;
			if (ids[mid].id < k)
				lo = mid + 1;
			else
				hi = mid;
		}
		if (lo == d->nholes || ids[lo].id != k)
			continue;
		size_t j = ids[lo].index;
		const plenum_hole *dh = &d->holes[j];
		double x = h->px - ox, y = oy - h->py;
		if (drawn[j] || !(hypot(x - dh->x, y - dh->y) <= SAME_PLACE_M) ||
		    !(fabs(h->dia - plenum_drill_diameter(dh->drill)) <= PLENUM_SNAP_WARN_IN * PLENUM_INCH))
			continue;
		drawn[j] = 1;
		h->meta = 1;
		h->id = k;
		h->drill = dh->drill;
	}
done:
	free(ids);
	free(drawn);
	return rc;
}

/* ---- reading ---- */

/* The root's width or height in metres. */
static int root_size(const svg_reader *r, xmlNodePtr root, const char *name, double *out)
{
	char *v = attr(root, name, NULL);
	if (!v)
		return fail(r, root,
		            "the drawing has no physical size: the root needs width and height with "
		            "units (for example width=\"228.6mm\"); in Inkscape, set them in Document "
		            "Properties");
	const char *why = NULL;
	double px;
	int rc = parse_length(v, out, &px, &why);
	char vc[64];
	clean(vc, sizeof vc, v);
	xmlFree(v);
	if (rc < 0)
		return fail(r, root, "%s=\"%s\" %s", name, vc, why);
	if (!(*out > 0) || *out > ABSURD_M)
		return fail(r, root, "%s=\"%s\" must be a positive size", name, vc);
	return 0;
}

int plenum_design_parse_svg(plenum_design *out, const char *data, size_t len,
                            const char *name, const plenum_load_options *opts)
{
	plenum_design_init(out);
	svg_reader r = {0};
	r.file = name;
	r.opts = opts;
	static const plenum_xml_read_options_ read = {
		.what = "an SVG drawing", .start_element = start_element, .big_lines = 1};
	xmlDocPtr doc = NULL;
	xmlNodePtr design = NULL;
	int rc = plenum_xml_read_(&doc, data, len, name, &read);
	if (rc < 0)
		goto done;
	xmlNodePtr root = xmlDocGetRootElement(doc);
	if (!is_svg(root, "svg")) {
		const char *ns = root && root->ns && root->ns->href ? (const char *)root->ns->href : "";
		rc = plenum_error(PLENUM_EINPUT,
		                  "%s:%ld: not an SVG drawing: the root element is '%s' %s%s%s, expected "
		                  "'svg' in namespace " SVG_NS " (xmlns=\"" SVG_NS "\")",
		                  name, line_of(root), root ? (const char *)root->name : "",
		                  *ns ? "in namespace '" : "in no namespace", ns, *ns ? "'" : "");
		goto done;
	}
	/* the page: width x height in metres; user units through the viewBox */
	if ((rc = root_size(&r, root, "width", &r.page_w)) < 0 ||
	    (rc = root_size(&r, root, "height", &r.page_h)) < 0)
		goto done;
	mat page;
	int uniform;
	char *vbt = attr(root, "viewBox", NULL);
	if (vbt) {
		xmlFree(vbt);
		if ((rc = viewbox_transform(&r, root, r.page_w, r.page_h, &page, &uniform)) < 0)
			goto done;
		if (!uniform && mat_similar(page))
			warn(&r, root, "the viewBox and width/height differ in aspect: the drawing is "
			               "scaled uniformly and centred (preserveAspectRatio)");
	} else {
		page = (mat){PX_M, 0, 0, PX_M, 0, 0}; /* user units are px */
	}
	walk_state st = {page, NULL, NULL, mat_similar(page) ? NULL : root, NULL, 0};
	if ((rc = collect_ids(&r, root)) < 0)
		goto done;
	if (r.nids)
		qsort(r.ids, r.nids, sizeof *r.ids, id_cmp);
	if ((rc = check_stylesheets(&r, root)) < 0 || (rc = walk(&r, root, &st, 1)) < 0)
		goto done;
	if ((rc = find_design(&r, root->children, 0, &design)) < 0)
		goto done;

	if (design) {
		if ((rc = read_metadata_design(&r, design, out)) < 0)
			goto done;
		if (opts && opts->base)
			warn(&r, NULL, "the design comes from its <metadata> (line %ld); the base design "
			               "is not used", line_of(design));
	} else if (opts && opts->base) {
		plenum_design_free(out);
		if ((rc = plenum_design_copy(out, opts->base)) < 0)
			goto done;
		plenum_design_clear_holes(out);
		out->provenance.present = 0;
	} else {
		plenum_design_name_from_path(out, name);
	}
	if (!design && r.nholes == 0) {
		rc = plenum_error(PLENUM_EINPUT,
		                  "%s: no holes in this drawing: plenum reads holes as <circle>, "
		                  "<ellipse> with rx = ry and Inkscape circles (sodipodi:type=\"arc\"); "
		                  "paths, rectangles and text are not holes%s",
		                  name, r.arcs_open ? " (and part arcs are skipped)" : "");
		goto done;
	}
	if (r.sheet && !design) {
		out->sheet.width = r.sheet_w;
		out->sheet.height = r.sheet_h;
	}
	double ox, oy;
	if (opts && opts->has_svg_origin) {
		ox = opts->svg_origin_x;
		oy = opts->svg_origin_y;
	} else if (r.sheet) {
		ox = r.sheet_cx;
		oy = r.sheet_cy;
	} else {
		ox = r.page_w / 2;
		oy = r.page_h / 2;
	}
	if (design && (rc = match_metadata(&r, out, ox, oy)) < 0)
		goto done;
	for (size_t i = 0; i < r.nholes; i++)
		if (!r.holes[i].meta && (rc = snap_found(&r, &r.holes[i], out)) < 0)
			goto done;
	if ((rc = assign_ids(&r, out)) < 0)
		goto done;
	for (size_t i = 0; i < r.nholes && rc == 0; i++) {
		const found_hole *h = &r.holes[i];
		if (h->meta)
			continue;
		double x = h->px - ox, y = oy - h->py; /* SVG's y points down, plenum's up */
		char dn[PLENUM_DRILL_NAME_MAX];
		if (design && warn_more(&r, WARN_ADDED))
			warn(&r, h->node,
			     "a circle drawn over the template, not in its design (<metadata>, line %ld): "
			     "added as hole %d (%s) at (%.3f in, %.3f in) from %s",
			     line_of(design), h->id, plenum_drill_name(dn, sizeof dn, h->drill), x / PLENUM_INCH, y / PLENUM_INCH,
			     opts && opts->has_svg_origin ? "--svg-origin"
			     : r.sheet                    ? "the centre of the sheet rectangle"
			                                  : "the centre of the page");
		rc = plenum_design_add_hole(out, h->id, x, y, h->drill);
	}
	for (int k = 0; k < 3 && rc == 0; k++)
		if (r.warned[k] > WARN_REPEAT)
			warn(&r, NULL, "and %zu more %s", r.warned[k] - WARN_REPEAT, repeat_what[k]);
done:
	free(r.holes);
	free(r.ids);
	if (doc)
		xmlFreeDoc(doc);
	return rc;
}
