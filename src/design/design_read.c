/* src/design/design_read.c: what the readers of every format share (see
 * plenum/design_io.h): the name a design takes from its file, and a
 * diameter read from a file snapped to the nearest drill. */
#include <stdio.h>
#include <string.h>
#include "plenum/common.h"
#include "plenum/design_io.h"
#include "plenum/drill.h"
#include "plenum/units.h"
#include "util/common_internal.h"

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
