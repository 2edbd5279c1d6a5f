/* src/study/study_spec.c: study specs (namespace urn:plenum:study:1, validated
 * against designs/plenum-study.xsd, compiled into the library), their cells,
 * the seeds derived from a cell's values and the fingerprint a finished
 * cell's file records.  Specs are hostile input exactly as designs are
 * (src/util/xml.c reads both): no DOCTYPE, no network, no external resources. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include "plenum/common.h"
#include "plenum/design_io.h"
#include "plenum/drill.h"
#include "plenum/units.h"
#include "study/study_internal.h"
#include "util/names_internal.h"
#include "util/xml_internal.h"

extern const char plenum_study_schema[];
extern const unsigned long plenum_study_schema_len;

#define SPEC_MAX ((size_t)1 << 20) /* bytes of a spec */

static const char *const axis_names[PLENUM_STUDY_AXES] = {
	"holes", "min-spacing", "drills", "array-size", "pendulum-length", "cone-radius", "supply"};

const char *plenum_study_axis_to_string(plenum_study_axis a)
{
	return PLENUM_NAME_OF_(axis_names, a, "unknown");
}

int plenum_study_axis_from_string(plenum_study_axis *out, const char *s)
{
	int i = PLENUM_NAME_INDEX_(axis_names, s, PLENUM_NAME_EXACT);
	if (i < 0)
		return plenum_error(PLENUM_EINPUT, "unknown axis '%s': use holes, min-spacing, drills, "
		                    "array-size, pendulum-length, cone-radius or supply", s ? s : "");
	*out = (plenum_study_axis)i;
	return 0;
}

/* ---- hashing: splitmix64's finaliser (Steele, Lea and Flood 2014), as in rng.c ---- */

uint64_t plenum_study_mix_(uint64_t x)
{
	x += 0x9e3779b97f4a7c15ull;
	x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
	x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
	return x ^ (x >> 31);
}

static uint64_t bits_of(double v)
{
	uint64_t u;
	memcpy(&u, &v, sizeof u);
	return u;
}

/* FNV-1a over bytes, folded through the mixer. */
static uint64_t hash_bytes(uint64_t h, const void *p, size_t n)
{
	const unsigned char *b = p;
	h ^= 0xcbf29ce484222325ull;
	for (size_t i = 0; i < n; i++) {
		h ^= b[i];
		h *= 0x100000001b3ull;
	}
	return plenum_study_mix_(h);
}

static uint64_t hash_u64(uint64_t h, uint64_t v)
{
	return hash_bytes(h, &v, sizeof v);
}

static plenum_xml_schema_ schema = PLENUM_XML_SCHEMA_("study", plenum_study_schema, plenum_study_schema_len);

/* ---- reading ---- */

typedef plenum_xml_at_ reader;

static int at(const reader *r, const char *attr, const char *detail)
{
	return plenum_xml_attr_error_(r, attr, detail);
}

static int is_ours(xmlNodePtr n, const char *name)
{
	return n->type == XML_ELEMENT_NODE && n->ns && n->ns->href &&
	       !strcmp((const char *)n->ns->href, PLENUM_STUDY_NS) &&
	       (!name || !strcmp((const char *)n->name, name));
}

/* Reads a whole number attribute within [lo, hi] when present. */
static int read_count(const reader *r, const char *attr, unsigned long long lo,
                      unsigned long long hi, unsigned long long *out)
{
	xmlChar *v = xmlGetNoNsProp(r->node, (const xmlChar *)attr);
	if (!v)
		return 0;
	unsigned long long u;
	int rc = plenum_parse_uint(&u, (const char *)v);
	xmlFree(v);
	if (rc < 0 || u < lo || u > hi) {
		char msg[128];
		snprintf(msg, sizeof msg, "expected a whole number from %llu to %llu", lo, hi);
		return at(r, attr, msg);
	}
	*out = u;
	return 0;
}

static int read_qty(const reader *r, const char *attr, plenum_quantity q, double *out)
{
	return plenum_xml_attr_qty_(r, attr, q, out);
}

/* Applies value v of axis a to design d. */
static void apply(plenum_design *d, plenum_study_axis a, const plenum_study_value_ *v)
{
	switch (a) {
	case PLENUM_AXIS_HOLES: break;
	case PLENUM_AXIS_MIN_SPACING: d->min_spacing = v->v; break;
	case PLENUM_AXIS_DRILLS:
		/* parse_value has read the text as a drill set already. */
		(void)plenum_drill_set_parse(&d->drills, v->text);
		break;
	case PLENUM_AXIS_ARRAY_SIZE:
		if (d->region.shape == PLENUM_REGION_DISC) {
			d->region.radius = v->v;
		} else {
			d->region.width = v->v;
			d->region.height = v->v;
		}
		break;
	case PLENUM_AXIS_PENDULUM_LENGTH: d->pendulum.length = v->v; break;
	case PLENUM_AXIS_CONE_RADIUS: d->pendulum.cone_radius = v->v; break;
	case PLENUM_AXIS_SUPPLY:
		if (v->flow) {
			d->air.supply = PLENUM_SUPPLY_FLOW;
			d->air.flow = v->v;
		} else {
			d->air.supply = PLENUM_SUPPLY_PRESSURE;
			d->air.plenum_pressure = v->v;
		}
		break;
	}
}

/* Parses one value of axis a from its text. */
static int parse_value(plenum_study_value_ *out, plenum_study_axis a, const char *text)
{
	memset(out, 0, sizeof *out);
	if (strlen(text) >= sizeof out->text)
		return plenum_error(PLENUM_EINPUT, "value '%.40s...' is too long", text);
	snprintf(out->text, sizeof out->text, "%s", text);
	switch (a) {
	case PLENUM_AXIS_HOLES: {
		unsigned long long u;
		if (plenum_parse_uint(&u, text) < 0 || u < 1 || u > PLENUM_STUDY_HOLES_MAX)
			return plenum_error(PLENUM_EINPUT, "hole count '%s' is not a whole number from 1 "
			                    "to %d", text, PLENUM_STUDY_HOLES_MAX);
		out->v = (double)u;
		return 0;
	}
	case PLENUM_AXIS_DRILLS: {
		char buf[48];
		snprintf(buf, sizeof buf, "%s", text);
		char *dash = strchr(buf, '-');
		int x, y;
		if (dash)
			*dash = '\0';
		if (plenum_drill_parse(&x, buf) < 0 || plenum_drill_parse(&y, dash ? dash + 1 : buf) < 0)
			return PLENUM_EINPUT;
		/* Number drills grow as their numbers fall. */
		out->small = x > y ? x : y;
		out->large = x > y ? y : x;
		plenum_drill_set set;
		return plenum_drill_set_parse(&set, text);
	}
	case PLENUM_AXIS_SUPPLY: {
		size_t n = strlen(text);
		int flow = (n >= 3 && !strcmp(text + n - 3, "cfm")) || strchr(text, '/') != NULL;
		out->flow = flow;
		return plenum_parse_quantity(&out->v, text, flow ? PLENUM_QTY_FLOW : PLENUM_QTY_PRESSURE);
	}
	default:
		return plenum_parse_quantity(&out->v, text, PLENUM_QTY_LENGTH);
	}
}

static int same_value(const plenum_study_value_ *a, const plenum_study_value_ *b)
{
	return a->v == b->v && a->small == b->small && a->large == b->large && a->flow == b->flow;
}

/* Reads an axis element: its values, each checked against the base design's
 * rules on its own. */
static int read_axis(const reader *r, plenum_study *s, plenum_study_axis a)
{
	plenum_study_axis_ *ax = &s->axes[a];
	xmlChar *v = xmlGetNoNsProp(r->node, (const xmlChar *)"values");
	int rc = 0;
	plenum_design scratch;
	plenum_violations viol = PLENUM_VIOLATIONS_INIT;
	plenum_design_init(&scratch);
	if (!v)
		return at(r, "values", "missing");
	ax->present = 1;
	ax->n = 0;
	const char *p = (const char *)v;
	while (*p) {
		while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')
			p++;
		if (!*p)
			break;
		const char *e = p;
		while (*e && *e != ' ' && *e != '\t' && *e != '\n' && *e != '\r')
			e++;
		char tok[64];
		size_t len = (size_t)(e - p);
		if (ax->n >= PLENUM_STUDY_VALUES_MAX) {
			char msg[96];
			snprintf(msg, sizeof msg, "more than %d values", PLENUM_STUDY_VALUES_MAX);
			rc = at(r, "values", msg);
			goto done;
		}
		if (len >= sizeof tok) {
			rc = at(r, "values", "a value longer than 63 characters");
			goto done;
		}
		memcpy(tok, p, len);
		tok[len] = '\0';
		p = e;
		plenum_study_value_ *val = &ax->values[ax->n];
		if (parse_value(val, a, tok) < 0) {
			rc = plenum_xml_attr_restate_(r, "values");
			goto done;
		}
		for (size_t k = 0; k < ax->n; k++)
			if (same_value(&ax->values[k], val)) {
				char msg[256];
				snprintf(msg, sizeof msg, "'%s' repeats '%s': every value of an axis must "
				         "differ", tok, ax->values[k].text);
				rc = at(r, "values", msg);
				goto done;
			}
		plenum_design_free(&scratch);
		if ((rc = plenum_design_copy(&scratch, &s->base)) < 0)
			goto done;
		plenum_design_clear_holes(&scratch);
		apply(&scratch, a, val);
		plenum_violations_free(&viol);
		if ((rc = plenum_design_validate(&scratch, &viol)) < 0)
			goto done;
		if (viol.count) {
			char msg[1024];
			snprintf(msg, sizeof msg, "value '%s': %s", tok, viol.items[0].message);
			rc = at(r, "values", msg);
			goto done;
		}
		ax->n++;
	}
	if (ax->n == 0)
		rc = at(r, "values", "no values");
done:
	xmlFree(v);
	plenum_violations_free(&viol);
	plenum_design_free(&scratch);
	return rc;
}

static int read_base(const reader *r, plenum_study *s, const char *dir,
                     const plenum_study_load_options *opts)
{
	if (opts && opts->base)
		return plenum_design_copy(&s->base, opts->base);
	xmlChar *v = xmlGetNoNsProp(r->node, (const xmlChar *)"design");
	if (!v)
		return at(r, "design", "missing");
	char path[8192];
	if (v[0] == '/' || !dir || !*dir)
		snprintf(path, sizeof path, "%s", (const char *)v);
	else
		snprintf(path, sizeof path, "%s/%s", dir, (const char *)v);
	xmlFree(v);
	plenum_design_free(&s->base);
	int rc = plenum_design_load(&s->base, path, NULL);
	if (rc < 0)
		return plenum_xml_attr_restate_(r, "design");
	plenum_violations viol = PLENUM_VIOLATIONS_INIT;
	plenum_design scratch;
	plenum_design_init(&scratch);
	if ((rc = plenum_design_copy(&scratch, &s->base)) == 0) {
		plenum_design_clear_holes(&scratch);
		rc = plenum_design_validate(&scratch, &viol);
		if (rc == 0 && viol.count) {
			char msg[1024];
			snprintf(msg, sizeof msg, "%.600s: %s", path, viol.items[0].message);
			rc = at(r, "design", msg);
		}
	}
	plenum_violations_free(&viol);
	plenum_design_free(&scratch);
	return rc;
}

static int read_elements(plenum_study *s, xmlNodePtr root, const char *name, const char *dir,
                         const plenum_study_load_options *opts)
{
	reader r = {name, root};
	unsigned long long u;
	int rc;
	xmlChar *nm = xmlGetNoNsProp(root, (const xmlChar *)"name");
	if (nm) {
		snprintf(s->name, sizeof s->name, "%s", (const char *)nm);
		xmlFree(nm);
		for (char *c = s->name; *c; c++)
			if ((unsigned char)*c < 0x20)
				return at(&r, "name", "control characters are not allowed");
	}
	u = s->seed;
	if ((rc = read_count(&r, "seed", 0, 999999999ull, &u)) < 0)
		return rc;
	s->seed = u;
	/* The base first: the axes' values are checked against it. */
	for (xmlNodePtr n = root->children; n; n = n->next)
		if (is_ours(n, "base")) {
			reader rb = {name, n};
			if ((rc = read_base(&rb, s, dir, opts)) < 0)
				return rc;
		}
	for (xmlNodePtr n = root->children; n; n = n->next) {
		if (!is_ours(n, NULL))
			continue;
		reader re = {name, n};
		const char *en = (const char *)n->name;
		if (!strcmp(en, "axes")) {
			for (xmlNodePtr a = n->children; a; a = a->next) {
				plenum_study_axis ax = PLENUM_AXIS_HOLES; /* set when the name is an axis */
				if (!is_ours(a, NULL) || plenum_study_axis_from_string(&ax, (const char *)a->name) < 0)
					continue;
				reader ra = {name, a};
				if ((rc = read_axis(&ra, s, ax)) < 0)
					return rc;
			}
		} else if (!strcmp(en, "cell")) {
			u = s->random;
			if ((rc = read_count(&re, "random", 0, 1000000, &u)) < 0)
				return rc;
			s->random = (unsigned)u;
			u = s->seeds;
			if ((rc = read_count(&re, "seeds", 0, 10000, &u)) < 0)
				return rc;
			s->seeds = (unsigned)u;
			u = (unsigned long long)s->evaluations;
			if ((rc = read_count(&re, "evaluations", 1, 100000000, &u)) < 0)
				return rc;
			s->evaluations = (long)u;
			xmlChar *alg = xmlGetNoNsProp(n, (const xmlChar *)"algorithm");
			if (alg) {
				rc = plenum_opt_algorithm_from_string(&s->algorithm, (const char *)alg);
				xmlFree(alg);
				if (rc < 0) {
					char msg[512];
					snprintf(msg, sizeof msg, "%s", plenum_error_message());
					return at(&re, "algorithm", msg);
				}
			}
		} else if (!strcmp(en, "evaluation")) {
			u = s->eval.releases;
			if ((rc = read_count(&re, "releases", 1, 1000000, &u)) < 0)
				return rc;
			s->eval.releases = (unsigned)u;
			if ((rc = read_qty(&re, "duration", PLENUM_QTY_DURATION, &s->eval.duration)) < 0 ||
			    (rc = read_qty(&re, "dt", PLENUM_QTY_DURATION, &s->eval.dt)) < 0)
				return rc;
			if (!(s->eval.duration > 0 && s->eval.duration <= 86400))
				return at(&re, "duration", "must be more than 0 and at most 24h");
			if (!(s->eval.dt > 0 && s->eval.dt <= s->eval.duration))
				return at(&re, "dt", "must be more than 0 and at most the duration");
			/* A bound far past any study's need that keeps the check below
			 * (one release) to a fraction of a second. */
			if (s->eval.duration / s->eval.dt > 1e7)
				return at(&re, "dt", "more than 10^7 steps per release");
			u = s->eval.seed;
			if ((rc = read_count(&re, "seed", 0, 999999999ull, &u)) < 0)
				return rc;
			s->eval.seed = u;
		} else if (!strcmp(en, "heat-map")) {
			xmlChar *x = xmlGetNoNsProp(n, (const xmlChar *)"x");
			xmlChar *y = xmlGetNoNsProp(n, (const xmlChar *)"y");
			plenum_study_axis ax = PLENUM_AXIS_HOLES, ay = PLENUM_AXIS_HOLES;
			rc = plenum_study_axis_from_string(&ax, x ? (const char *)x : "");
			if (rc == 0)
				rc = plenum_study_axis_from_string(&ay, y ? (const char *)y : "");
			xmlFree(x);
			xmlFree(y);
			if (rc < 0) {
				char msg[512];
				snprintf(msg, sizeof msg, "%s", plenum_error_message());
				return at(&re, "x", msg);
			}
			if (ax == ay)
				return at(&re, "y", "the heat map needs two different axes");
			s->heat_x = (int)ax;
			s->heat_y = (int)ay;
		}
	}
	/* A heat map's axes must be ones the study varies. */
	if (s->heat_x >= 0 && (!s->axes[s->heat_x].present || !s->axes[s->heat_y].present))
		return plenum_error(PLENUM_EINPUT, "%s: the heat map's axes %s and %s must both be "
		                    "axes of the study", name, axis_names[s->heat_x], axis_names[s->heat_y]);
	/* The evaluation's own rules judge its options: one release over the
	 * base's sheet without holes costs a millisecond, and a spec it refuses
	 * fails here, before any folder is made, not in the first task. */
	{
		plenum_design bare;
		plenum_eval_options eo = s->eval;
		plenum_eval_result er;
		eo.releases = 1;
		eo.threads = 1;
		plenum_design_init(&bare);
		rc = plenum_design_copy(&bare, &s->base);
		if (rc == 0) {
			plenum_design_clear_holes(&bare);
			rc = plenum_evaluate(&er, &bare, &eo);
		}
		plenum_design_free(&bare);
		if (rc == PLENUM_EINPUT) {
			char msg[1024];
			snprintf(msg, sizeof msg, "%s", plenum_error_message());
			return plenum_error(PLENUM_EINPUT, "%s: element 'evaluation': %s", name, msg);
		}
		if (rc < 0)
			return rc;
	}
	if (s->random == 0 && s->seeds == 0)
		return plenum_error(PLENUM_EINPUT, "%s: element 'cell': random=\"0\" and seeds=\"0\" "
		                    "leave nothing to compute", name);
	s->cells = 1;
	for (int a = 0; a < PLENUM_STUDY_AXES; a++) {
		size_t n = s->axes[a].present ? s->axes[a].n : 1;
		if (s->cells > PLENUM_STUDY_CELLS_MAX / n)
			return plenum_error(PLENUM_EINPUT, "%s: the axes make more than %d cells; split the "
			                    "study", name, PLENUM_STUDY_CELLS_MAX);
		s->cells *= n;
	}
	return 0;
}

static plenum_study *study_new(void)
{
	plenum_study *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	plenum_design_init(&s->base);
	snprintf(s->name, sizeof s->name, "study");
	s->seed = 1;
	s->random = 20;
	s->seeds = 1;
	s->evaluations = 200;
	s->algorithm = PLENUM_OPT_DEFAULT;
	plenum_eval_options eo = PLENUM_EVAL_OPTIONS_INIT;
	s->eval = eo;
	s->heat_x = s->heat_y = -1;
	return s;
}

int plenum_study_parse(plenum_study **out, const char *data, size_t len, const char *name,
                       const char *dir, const plenum_study_load_options *opts)
{
	static const plenum_xml_read_options_ read = {.what = "a study"};
	plenum_study *s = NULL;
	xmlDocPtr doc = NULL;
	plenum_xml_capture_ cap;
	int rc = 0;
	*out = NULL;
	if (len > SPEC_MAX)
		return plenum_error(PLENUM_EINPUT, "%s: larger than the limit of %zu bytes", name, SPEC_MAX);
	if ((rc = plenum_xml_read_(&doc, data, len, name, &read)) < 0)
		return rc;
	if (!(s = study_new())) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	if (!(s->spec = malloc(len + 1))) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	memcpy(s->spec, data, len);
	s->spec[len] = '\0';
	s->spec_len = len;
	xmlNodePtr root = xmlDocGetRootElement(doc);
	if (!root || !is_ours(root, "study")) {
		rc = plenum_error(PLENUM_EINPUT, "%s:%ld: not a plenum study: the root element is '%s', "
		                  "expected 'study' in namespace %s", name, root ? xmlGetLineNo(root) : 1,
		                  root ? (const char *)root->name : "", PLENUM_STUDY_NS);
		goto done;
	}
	if ((rc = plenum_xml_validate_(&schema, doc, &cap)) < 0)
		goto done;
	if (rc > 0) {
		/* An axis' value that the schema refuses is explained in plenum's
		 * words (the accepted units, the drill table) when its reader can. */
		plenum_study_axis ax = PLENUM_AXIS_HOLES; /* set when the name is an axis */
		if (cap.node && cap.node->type == XML_ELEMENT_NODE && is_ours(cap.node, NULL) &&
		    plenum_study_axis_from_string(&ax, (const char *)cap.node->name) == 0) {
			plenum_study *scratch = study_new();
			reader ra = {name, cap.node};
			rc = scratch ? read_axis(&ra, scratch, ax) : 0;
			plenum_study_free(scratch);
			if (rc < 0)
				goto done;
		}
		char msg[512];
		plenum_xml_plain_names_(msg, sizeof msg, cap.message);
		rc = plenum_error(PLENUM_EINPUT, "%s:%d: %s", name, cap.line, cap.have ? msg : "invalid");
		goto done;
	}
	if ((rc = read_elements(s, root, name, dir, opts)) < 0)
		goto done;
	*out = s;
	s = NULL;
done:
	if (doc)
		xmlFreeDoc(doc);
	plenum_study_free(s);
	return rc;
}

int plenum_study_load(plenum_study **out, const char *path, const plenum_study_load_options *opts)
{
	plenum_buf b = PLENUM_BUF_INIT;
	*out = NULL;
	int rc = plenum_read_file(&b, path, SPEC_MAX);
	if (rc == 0) {
		char dir[4096];
		const char *slash = strrchr(path, '/');
		if (slash)
			snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);
		else
			snprintf(dir, sizeof dir, ".");
		if (slash == path)
			snprintf(dir, sizeof dir, "/");
		rc = plenum_study_parse(out, b.data, b.len, path, dir, opts);
	}
	plenum_buf_free(&b);
	return rc;
}

void plenum_study_free(plenum_study *s)
{
	if (!s)
		return;
	plenum_design_free(&s->base);
	free(s->spec);
	free(s);
}

const char *plenum_study_spec_bytes(const plenum_study *s, size_t *len)
{
	*len = s->spec_len;
	return s->spec;
}

const plenum_design *plenum_study_base(const plenum_study *s)
{
	return &s->base;
}

/* ---- cells ---- */

size_t plenum_study_cell_count(const plenum_study *s)
{
	return s->cells;
}

unsigned plenum_study_task_count(const plenum_study *s)
{
	return s->random + s->seeds;
}

void plenum_study_cell_coords_(const plenum_study *s, size_t cell, size_t idx[PLENUM_STUDY_AXES])
{
	for (int a = PLENUM_STUDY_AXES - 1; a >= 0; a--) {
		size_t n = s->axes[a].present ? s->axes[a].n : 1;
		idx[a] = cell % n;
		cell /= n;
	}
}

const char *plenum_study_cell_name(const plenum_study *s, size_t cell, char *buf, size_t n)
{
	size_t idx[PLENUM_STUDY_AXES], o = 0;
	plenum_study_cell_coords_(s, cell, idx);
	buf[0] = '\0';
	for (int a = 0; a < PLENUM_STUDY_AXES; a++) {
		if (!s->axes[a].present)
			continue;
		const char *t = s->axes[a].values[idx[a]].text;
		int w = snprintf(buf + o, o < n ? n - o : 0, "%s%s-", o ? "_" : "", axis_names[a]);
		o += w > 0 ? (size_t)w : 0;
		/* Only letters, digits, '.', '+' and '-' reach a file name. */
		for (; *t && o + 1 < n; t++) {
			char c = *t;
			if (c == '#')
				continue;
			int ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
			         c == '.' || c == '+' || c == '-';
			buf[o++] = ok ? c : '_';
		}
		if (o >= n)
			o = n - 1;
		buf[o] = '\0';
	}
	if (!o)
		snprintf(buf, n, "base");
	return buf;
}

long plenum_study_cell_find(const plenum_study *s, const char *name)
{
	char b[PLENUM_STUDY_NAME_MAX_];
	for (size_t c = 0; c < s->cells; c++)
		if (!strcmp(plenum_study_cell_name(s, c, b, sizeof b), name))
			return (long)c;
	return -1;
}

size_t plenum_study_cell_holes(const plenum_study *s, size_t cell)
{
	size_t idx[PLENUM_STUDY_AXES];
	plenum_study_cell_coords_(s, cell, idx);
	if (s->axes[PLENUM_AXIS_HOLES].present)
		return (size_t)s->axes[PLENUM_AXIS_HOLES].values[idx[PLENUM_AXIS_HOLES]].v;
	return s->base.nholes ? s->base.nholes : 20;
}

int plenum_study_cell_design(plenum_design *out, const plenum_study *s, size_t cell)
{
	size_t idx[PLENUM_STUDY_AXES];
	plenum_design_init(out);
	int rc = plenum_design_copy(out, &s->base);
	if (rc < 0)
		return rc;
	plenum_design_clear_holes(out);
	out->provenance.present = 0;
	plenum_study_cell_coords_(s, cell, idx);
	for (int a = 0; a < PLENUM_STUDY_AXES; a++)
		if (s->axes[a].present)
			apply(out, (plenum_study_axis)a, &s->axes[a].values[idx[a]]);
	plenum_study_cell_name(s, cell, out->name, sizeof out->name);
	return 0;
}

uint64_t plenum_study_cell_seed(const plenum_study *s, size_t cell)
{
	size_t idx[PLENUM_STUDY_AXES];
	plenum_study_cell_coords_(s, cell, idx);
	uint64_t h = plenum_study_mix_(s->seed ^ 0x7374756479ull);
	for (int a = 0; a < PLENUM_STUDY_AXES; a++) {
		if (!s->axes[a].present)
			continue;
		const plenum_study_value_ *v = &s->axes[a].values[idx[a]];
		uint64_t x = bits_of(v->v) ^ ((uint64_t)v->small << 40) ^ ((uint64_t)v->large << 48) ^
		             ((uint64_t)v->flow << 63);
		h = plenum_study_mix_(h ^ plenum_study_mix_(((uint64_t)a + 1) * 0x100000001b3ull) ^
		                      plenum_study_mix_(x));
	}
	return h;
}

uint64_t plenum_study_task_seed(const plenum_study *s, size_t cell, unsigned task)
{
	/* Random layouts and optimisations draw from disjoint families, so
	 * adding random layouts leaves the optimisations' seeds alone. */
	uint64_t family = task < s->random ? 0x52ull : 0x4full;
	uint64_t k = task < s->random ? task : task - s->random;
	return plenum_study_mix_(plenum_study_cell_seed(s, cell) ^ plenum_study_mix_(family << 56 ^ k));
}

long plenum_study_task_cost(const plenum_study *s, unsigned task)
{
	/* An optimisation re-scores its best twice: the optimiser's held-out
	 * score and the study's own, which also gives the valve setting. */
	return task < s->random ? 1 : s->evaluations + 2;
}

uint64_t plenum_study_cell_fingerprint(const plenum_study *s, size_t cell)
{
	plenum_design d;
	plenum_buf b = PLENUM_BUF_INIT;
	uint64_t h = hash_bytes(0, "plenum study cell 1 " PLENUM_VERSION, strlen("plenum study cell 1 " PLENUM_VERSION));
	if (plenum_study_cell_design(&d, s, cell) == 0 && plenum_design_write_xml(&d, &b) == 0)
		h = hash_bytes(h, b.data, b.len);
	plenum_design_free(&d);
	plenum_buf_free(&b);
	h = hash_u64(h, plenum_study_cell_holes(s, cell));
	h = hash_u64(h, s->random);
	h = hash_u64(h, s->seeds);
	h = hash_u64(h, (uint64_t)s->evaluations);
	h = hash_u64(h, (uint64_t)s->algorithm);
	h = hash_u64(h, s->eval.releases);
	h = hash_u64(h, bits_of(s->eval.duration));
	h = hash_u64(h, bits_of(s->eval.dt));
	h = hash_u64(h, s->eval.seed);
	h = hash_u64(h, (uint64_t)s->eval.model);
	return hash_u64(h, plenum_study_cell_seed(s, cell));
}
