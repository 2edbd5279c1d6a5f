/* src/design/design_io.c: formats by name and extension, loading and saving
 * designs, and the paper's tab-separated hole file (Appendix III reads it as
 * x, y, diameter in metres; plenum reads every line, defect 5). */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "plenum/common.h"
#include "plenum/design_io.h"
#include "plenum/drill.h"
#include "plenum/units.h"
#include "util/c_locale.h"
#include "util/names.h"

static const char *const format_names[] = {[PLENUM_FORMAT_AUTO] = "auto", [PLENUM_FORMAT_XML] = "xml",
                                           [PLENUM_FORMAT_TSV] = "tsv", [PLENUM_FORMAT_SVG] = "svg"};

const char *plenum_format_to_string(plenum_format f)
{
	return PLENUM_NAME_OF_(format_names, f, "auto");
}

int plenum_format_from_string(plenum_format *out, const char *s)
{
	int i = PLENUM_NAME_INDEX_(format_names, s, PLENUM_NAME_EXACT);
	if (i < 0)
		return plenum_error(PLENUM_EINPUT, "'%s' is not a design format: use xml, tsv or svg",
		                    s ? s : "");
	*out = (plenum_format)i;
	return 0;
}

plenum_format plenum_format_from_path(const char *path)
{
	char ext[16];
	plenum_path_extension(path, ext, sizeof ext);
	int i = PLENUM_NAME_INDEX_(format_names, ext, PLENUM_NAME_EXACT); /* ".auto" is AUTO too */
	return i < 0 ? PLENUM_FORMAT_AUTO : (plenum_format)i;
}

/* The format of a file whose name does not tell (standard input): an SVG
 * drawing or an XML design by their first element, else a hole file. */
static plenum_format sniff_format(const char *data, size_t len)
{
	size_t i = 0;
	if (len >= 3 && !memcmp(data, "\xef\xbb\xbf", 3))
		i = 3;
	while (i < len && isspace((unsigned char)data[i]))
		i++;
	if (i >= len || data[i] != '<')
		return PLENUM_FORMAT_TSV;
	size_t n = len - i < 4096 ? len - i : 4096;
	for (size_t k = i; k + 4 <= i + n; k++)
		if (!memcmp(data + k, "<svg", 4) || (k + 5 <= i + n && !memcmp(data + k, ":svg", 4)))
			return PLENUM_FORMAT_SVG;
	return PLENUM_FORMAT_XML;
}

int plenum_design_parse(plenum_design *out, const char *data, size_t len, const char *name,
                        const plenum_load_options *opts)
{
	plenum_load_options o = PLENUM_LOAD_OPTIONS_INIT;
	if (opts)
		o = *opts;
	plenum_format f = o.format != PLENUM_FORMAT_AUTO ? o.format : plenum_format_from_path(name);
	if (f == PLENUM_FORMAT_AUTO && !strcmp(name, "<stdin>"))
		f = sniff_format(data, len);
	switch (f) {
	case PLENUM_FORMAT_XML: return plenum_design_parse_xml(out, data, len, name, &o);
	case PLENUM_FORMAT_TSV: return plenum_design_parse_tsv(out, data, len, name, &o);
	case PLENUM_FORMAT_SVG: return plenum_design_parse_svg(out, data, len, name, &o);
	default:
		plenum_design_init(out);
		return plenum_error(PLENUM_EINPUT,
		                    "%s: cannot tell the format from the name: use a .xml, .tsv or .svg file",
		                    name);
	}
}

int plenum_design_load(plenum_design *out, const char *path, const plenum_load_options *opts)
{
	plenum_buf b = PLENUM_BUF_INIT;
	int rc = plenum_read_file(&b, path, PLENUM_FILE_MAX);
	if (rc < 0) {
		plenum_design_init(out);
		return rc;
	}
	rc = plenum_design_parse(out, b.data, b.len, !strcmp(path, "-") ? "<stdin>" : path, opts);
	plenum_buf_free(&b);
	return rc;
}

int plenum_design_save(const plenum_design *d, const char *path, plenum_format fmt)
{
	if (fmt == PLENUM_FORMAT_AUTO)
		fmt = plenum_format_from_path(path);
	plenum_buf b = PLENUM_BUF_INIT;
	int rc;
	switch (fmt) {
	case PLENUM_FORMAT_XML: rc = plenum_design_write_xml(d, &b); break;
	case PLENUM_FORMAT_TSV: rc = plenum_design_write_tsv(d, &b); break;
	case PLENUM_FORMAT_SVG:
		return plenum_error(PLENUM_EINPUT,
		                    "%s: designs are written as .xml or .tsv; an SVG drawing of a design "
		                    "is made by `plenum template`", path);
	default:
		return plenum_error(PLENUM_EINPUT, "%s: cannot tell the format from the name: use .xml or .tsv",
		                    path);
	}
	if (rc == 0)
		rc = plenum_write_file_atomic(path, b.data, b.len);
	plenum_buf_free(&b);
	return rc;
}

void plenum_design_name_from_path(plenum_design *d, const char *path)
{
	const char *slash = strrchr(path, '/');
	const char *base = slash ? slash + 1 : path;
	size_t n = strcspn(base, ".");
	if (n == 0 || !strcmp(path, "<stdin>"))
		return;
	if (n >= sizeof d->name)
		n = sizeof d->name - 1;
	memcpy(d->name, base, n);
	d->name[n] = '\0';
}

/* ---- the paper's hole file ---- */

int plenum_drill_snap(int *out, double diameter_m, const char *where,
                      const plenum_load_options *opts)
{
	double dist;
	int drill = plenum_drill_nearest(diameter_m, PLENUM_DRILL_MIN, PLENUM_DRILL_MAX, &dist);
	/* The base design's own drills (metric ones too) compete with the number
	 * drills: a 2.5 mm circle is the 2.5mm drill a maker listed, not #40. */
	if (opts && opts->base && opts->base->drills.count) {
		double d2;
		int alt = plenum_drill_set_nearest(&opts->base->drills, diameter_m, &d2);
		if (d2 < dist) {
			drill = alt;
			dist = d2;
		}
	}
	char name[PLENUM_DRILL_NAME_MAX];
	plenum_drill_name(name, sizeof name, drill);
	if (!(dist <= PLENUM_SNAP_REFUSE_IN * PLENUM_INCH)) {
		int a, b;
		plenum_drill_two_nearest(diameter_m, &a, &b);
		return plenum_error(PLENUM_EINPUT,
		                    "%s: diameter %.4f in is not a number drill: the nearest are "
		                    "#%d (%.4f in) and #%d (%.4f in)",
		                    where, diameter_m / PLENUM_INCH, a, plenum_drill_inches(a), b,
		                    plenum_drill_inches(b));
	}
	if (dist > PLENUM_SNAP_WARN_IN * PLENUM_INCH && opts && opts->warn) {
		char msg[512];
		locale_t old = plenum_c_locale_push();
		snprintf(msg, sizeof msg, "%s: diameter %.4f in taken as %s (%.4f in), %.4f in away",
		         where, diameter_m / PLENUM_INCH, name, plenum_drill_inches(drill),
		         dist / PLENUM_INCH);
		plenum_c_locale_pop(old);
		opts->warn(msg, opts->payload);
	}
	*out = drill;
	return 0;
}

int plenum_design_parse_tsv(plenum_design *out, const char *data, size_t len, const char *name,
                            const plenum_load_options *opts)
{
	int rc = 0;
	if (opts && opts->base) {
		if ((rc = plenum_design_copy(out, opts->base)) < 0)
			return rc;
		plenum_design_clear_holes(out);
		out->provenance.present = 0;
	} else {
		plenum_design_init(out);
		plenum_design_name_from_path(out, name);
	}
	if (len == 0)
		return plenum_error(PLENUM_EINPUT, "%s: the file is empty: expected one hole a line, "
		                                   "x<TAB>y<TAB>diameter in metres", name);
	if (memchr(data, '\0', len))
		return plenum_error(PLENUM_EINPUT, "%s: binary data, not a tab-separated hole file", name);
	size_t line = 0;
	const char *p = data, *end = data + len;
	while (p < end && rc == 0) {
		const char *eol = memchr(p, '\n', (size_t)(end - p));
		if (!eol)
			eol = end;
		line++;
		char buf[512];
		size_t n = (size_t)(eol - p);
		if (n >= sizeof buf) {
			rc = plenum_error(PLENUM_EINPUT, "%s:%zu: line too long", name, line);
			break;
		}
		memcpy(buf, p, n);
		buf[n] = '\0';
		p = eol + 1;
		if (n && buf[n - 1] == '\r')
			buf[--n] = '\0';
		char *s = buf;
		while (*s == ' ' || *s == '\t')
			s++;
		if (!*s || *s == '#')
			continue;
		char *field[4] = {0};
		int nf = 0;
		for (char *tok = strtok(s, " \t"); tok; tok = strtok(NULL, " \t")) {
			if (nf == 4)
				break;
			field[nf++] = tok;
		}
		if (nf != 3) {
			rc = plenum_error(PLENUM_EINPUT,
			                  "%s:%zu: expected 3 fields (x, y, diameter in metres), found %d",
			                  name, line, nf);
			break;
		}
		double v[3];
		static const char *const what[3] = {"x", "y", "diameter"};
		for (int k = 0; k < 3; k++) {
			if (plenum_parse_number(&v[k], field[k]) < 0) {
				return plenum_error(PLENUM_EINPUT,
				                    "%s:%zu: %s '%s' is not a number (metres, no unit, in this file)",
				                    name, line, what[k], field[k]);
			}
			if (fabs(v[k]) > 1e3)
				return plenum_error(PLENUM_EINPUT, "%s:%zu: %s %g m is absurd", name, line,
				                    what[k], v[k]);
		}
		if (!(v[2] > 0))
			return plenum_error(PLENUM_EINPUT, "%s:%zu: diameter %g m must be positive", name,
			                    line, v[2]);
		char where[PLENUM_NAME_MAX + 1024];
		int drill;
		snprintf(where, sizeof where, "%s:%zu", name, line);
		if ((rc = plenum_drill_snap(&drill, v[2], where, opts)) < 0)
			return rc;
		rc = plenum_design_add_hole(out, (int)out->nholes + 1, v[0], v[1], drill);
	}
	return rc;
}

int plenum_design_write_tsv(const plenum_design *d, plenum_buf *b)
{
	char x[40], y[40], dia[40];
	for (size_t i = 0; i < d->nholes; i++) {
		const plenum_hole *h = &d->holes[i];
		int rc = plenum_buf_printf(b, "%s\t%s\t%s\n", plenum_format_number(x, sizeof x, h->x),
		                           plenum_format_number(y, sizeof y, h->y),
		                           plenum_format_number(dia, sizeof dia, plenum_hole_diameter(h)));
		if (rc < 0)
			return rc;
	}
	return 0;
}
