/* src/design/design_tsv.c: the paper's tab-separated hole file, read and
 * written (Appendix III reads it as x, y, diameter in metres; plenum reads
 * every line, defect 5). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "plenum/common.h"
#include "plenum/design_io.h"
#include "plenum/drill.h"
#include "plenum/units.h"
#include "util/common_internal.h"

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
