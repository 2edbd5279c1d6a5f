/* src/track/track_table.c: the table `plenum track` writes, read back: a
 * header naming its columns, then one row per frame (see
 * plenum/track_table.h).  Rows whose status is not ok count as missing. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "util/common_internal.h"
#include "plenum/common.h"
#include "plenum/track_table.h"
#include "plenum/units.h"

#define TRACK_ROWS_MAX 10000000   /* rows of a track table; more are refused */

void plenum_tracked_run_free(plenum_tracked_run *t)
{
	free(t->frame);
	free(t->t);
	free(t->x);
	free(t->y);
	free(t->r);
	memset(t, 0, sizeof *t);
}

static int track_grow(plenum_tracked_run *t, size_t *cap)
{
	size_t c = *cap ? *cap * 2 : 1024;
	size_t *f = realloc(t->frame, c * sizeof *f);
	if (f)
		t->frame = f;
	double *a = f ? realloc(t->t, c * sizeof *a) : NULL;
	if (a)
		t->t = a;
	double *b = a ? realloc(t->x, c * sizeof *b) : NULL;
	if (b)
		t->x = b;
	double *d = b ? realloc(t->y, c * sizeof *d) : NULL;
	if (d)
		t->y = d;
	double *e = d ? realloc(t->r, c * sizeof *e) : NULL;
	if (e)
		t->r = e;
	if (!e)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	*cap = c;
	return 0;
}

enum { C_FRAME, C_T, C_XPX, C_YPX, C_RPX, C_XMM, C_YMM, C_RMM, C_STATUS, C_COUNT };
static const char *const track_columns[C_COUNT] = {"frame", "t",    "x_px", "y_px",  "r_px",
                                                   "x_mm",  "y_mm", "r_mm", "status"};

/* Splits line at sep into at most max fields (NUL-terminating them in
 * place); returns the number of fields, max + 1 when there are more. */
static size_t split(char *line, char sep, char **field, size_t max)
{
	size_t n = 0;
	char *p = line;
	for (;;) {
		if (n == max)
			return max + 1;
		field[n++] = p;
		char *q = strchr(p, sep);
		if (!q)
			break;
		*q = '\0';
		p = q + 1;
	}
	return n;
}

int plenum_tracked_run_parse(plenum_tracked_run *out, const char *data, size_t len,
                             const char *name)
{
	char *copy = NULL;
	char *field[64];
	int col[C_COUNT];
	size_t cap = 0, nf = 0, line_no = 0, first_frame = 0, last_frame = 0;
	double first_t = 0.0, last_t = 0.0;
	int rc = 0, header = 0;
	char sep = ',';
	memset(out, 0, sizeof *out);
	if (!name)
		name = "track";
	copy = malloc(len + 1);
	if (!copy)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	memcpy(copy, data, len);
	copy[len] = '\0';
	if (memchr(copy, '\0', len)) {
		rc = plenum_error(PLENUM_EINPUT, "%s: not a text table (a NUL byte)", name);
		goto done;
	}
	char *p = copy;
	while (*p) {
		char *nl = strchr(p, '\n');
		if (nl)
			*nl = '\0';
		char *line = p;
		p = nl ? nl + 1 : p + strlen(p);
		line_no++;
		size_t ll = strlen(line);
		if (ll && line[ll - 1] == '\r')
			line[--ll] = '\0';
		if (ll == 0)
			continue;
		if (!header) {
			sep = strchr(line, '\t') ? '\t' : ',';
			nf = split(line, sep, field, 64);
			if (nf > 64) {
				rc = plenum_error(PLENUM_EINPUT, "%s:%zu: more than 64 columns", name, line_no);
				goto done;
			}
			for (int c = 0; c < C_COUNT; c++) {
				col[c] = -1;
				for (size_t i = 0; i < nf; i++)
					if (!strcmp(field[i], track_columns[c]))
						col[c] = (int)i;
			}
			if (col[C_FRAME] < 0 || col[C_T] < 0 || col[C_STATUS] < 0 || col[C_XPX] < 0 ||
			    col[C_YPX] < 0 || col[C_RPX] < 0) {
				rc = plenum_error(PLENUM_EINPUT,
				                  "%s:%zu: not a table of `plenum track` (the header needs "
				                  "frame, t, x_px, y_px, r_px and status)",
				                  name, line_no);
				goto done;
			}
			out->metric = col[C_XMM] >= 0 && col[C_YMM] >= 0 && col[C_RMM] >= 0;
			header = 1;
			continue;
		}
		size_t n = split(line, sep, field, 64);
		if (n != nf) {
			rc = plenum_error(PLENUM_EINPUT, "%s:%zu: %zu fields, expected %zu as in the header",
			                  name, line_no, n > 64 ? (size_t)65 : n, nf);
			goto done;
		}
		if (out->rows >= TRACK_ROWS_MAX) {
			rc = plenum_error(PLENUM_EINPUT, "%s: more than %d rows", name, TRACK_ROWS_MAX);
			goto done;
		}
		unsigned long long frame;
		double t;
		if (plenum_parse_uint(&frame, field[col[C_FRAME]]) < 0 || frame > (1ull << 40)) {
			rc = plenum_error(PLENUM_EINPUT, "%s:%zu: frame '%s' is not a frame number", name,
			                  line_no, field[col[C_FRAME]]);
			goto done;
		}
		if (plenum_parse_number(&t, field[col[C_T]]) < 0 || t < 0.0 || t > 1e9) {
			rc = plenum_error(PLENUM_EINPUT, "%s:%zu: t '%s' is not a time in s", name, line_no,
			                  field[col[C_T]]);
			goto done;
		}
		if (out->rows && (frame <= last_frame || !(t > last_t))) {
			rc = plenum_error(PLENUM_EINPUT, "%s:%zu: frames and times must increase", name,
			                  line_no);
			goto done;
		}
		if (!out->rows) {
			first_frame = (size_t)frame;
			first_t = t;
		}
		last_frame = (size_t)frame;
		last_t = t;
		out->rows++;
		if (strcmp(field[col[C_STATUS]], "ok")) {
			out->missing++;
			continue;
		}
		/* Every position field must be a number, the ones not used too: a
		 * table that fails this is not what `plenum track` wrote. */
		static const int all[6] = {C_XMM, C_YMM, C_RMM, C_XPX, C_YPX, C_RPX};
		double v[6];
		for (int k = out->metric ? 0 : 3; k < 6; k++) {
			const char *text = field[col[all[k]]];
			if (plenum_parse_number(&v[k], text) < 0 || fabs(v[k]) > 1e9) {
				rc = plenum_error(PLENUM_EINPUT, "%s:%zu: %s '%s' is not a number", name, line_no,
				                  track_columns[all[k]], text);
				goto done;
			}
		}
		if (!out->metric)
			memcpy(v, v + 3, 3 * sizeof *v);
		if (out->n == cap && (rc = track_grow(out, &cap)) < 0)
			goto done;
		double f = out->metric ? 1e-3 : 1.0;
		out->frame[out->n] = (size_t)frame;
		out->t[out->n] = t;
		out->x[out->n] = v[0] * f;
		out->y[out->n] = v[1] * f;
		out->r[out->n] = v[2] * f;
		out->n++;
	}
	if (!header) {
		rc = plenum_error(PLENUM_EINPUT, "%s: empty (no header line)", name);
		goto done;
	}
	if (out->n < 2 || last_frame == first_frame) {
		rc = plenum_error(PLENUM_EINPUT, "%s: fewer than 2 tracked positions", name);
		goto done;
	}
	out->interval = (last_t - first_t) / (double)(last_frame - first_frame);
done:
	free(copy);
	return rc;
}

int plenum_tracked_run_load(plenum_tracked_run *out, const char *path)
{
	plenum_buf b = PLENUM_BUF_INIT;
	memset(out, 0, sizeof *out);
	int rc = plenum_read_file(&b, path, PLENUM_FILE_MAX);
	if (rc == 0)
		rc = plenum_tracked_run_parse(out, b.data ? b.data : "", b.len,
		                              strcmp(path, "-") ? path : "standard input");
	plenum_buf_free(&b);
	return rc;
}

int plenum_tracked_run_copy(plenum_tracked_run *out, const plenum_tracked_run *in)
{
	size_t cap = 0;
	memset(out, 0, sizeof *out);
	while (cap < in->n)
		if (track_grow(out, &cap) < 0)
			return PLENUM_ENOMEM;
	out->n = in->n;
	out->rows = in->rows;
	out->missing = in->missing;
	out->metric = in->metric;
	out->interval = in->interval;
	if (in->n) {
		memcpy(out->frame, in->frame, in->n * sizeof *out->frame);
		memcpy(out->t, in->t, in->n * sizeof *out->t);
		memcpy(out->x, in->x, in->n * sizeof *out->x);
		memcpy(out->y, in->y, in->n * sizeof *out->y);
		memcpy(out->r, in->r, in->n * sizeof *out->r);
	}
	return 0;
}
