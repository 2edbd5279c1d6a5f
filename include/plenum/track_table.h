/* plenum/track_table.h: the table `plenum track` writes (see
 * plenum_track_series_write in track.h), read back for `plenum report`
 * (src/track/track_table.c). */
#ifndef PLENUM_TRACK_TABLE_H
#define PLENUM_TRACK_TABLE_H

#include <stddef.h>
#include "common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The rows of a track table that have a position.  Lengths are m when the
 * table has the x_mm, y_mm and r_mm columns (metric), else px. */
typedef struct {
	size_t n;          /* rows with a position */
	size_t rows;       /* rows read, missing ones included */
	size_t missing;    /* rows whose status is not ok */
	int metric;        /* 1: x, y, r in m (from the _mm columns); 0: in px */
	double interval;   /* s, time between frames (from the frame and t columns) */
	size_t *frame;     /* frame numbers */
	double *t;         /* s */
	double *x, *y, *r; /* offset from the rest position and distance from it */
} plenum_tracked_run;
#define PLENUM_TRACKED_RUN_INIT                                                       \
	{.n = 0, .rows = 0, .missing = 0, .metric = 0, .interval = 0.0, .frame = NULL,   \
	 .t = NULL, .x = NULL, .y = NULL, .r = NULL}

/* Parses the CSV (or TSV) of `plenum track`: a header naming at least
 * frame, t, x_px, y_px, r_px and status, then one row per frame; a row
 * whose status is not "ok" counts as missing.  name prefixes messages,
 * which give the line and the field at fault.  The caller frees out with
 * plenum_tracked_run_free, even on failure. */
int plenum_tracked_run_parse(plenum_tracked_run *out, const char *data, size_t len,
                             const char *name);
/* Reads and parses a file ("-": standard input). */
int plenum_tracked_run_load(plenum_tracked_run *out, const char *path);
/* A deep copy of in; the caller frees out, even on failure. */
int plenum_tracked_run_copy(plenum_tracked_run *out, const plenum_tracked_run *in);
void plenum_tracked_run_free(plenum_tracked_run *t);

#ifdef __cplusplus
}
#endif
#endif
