/* plenum/drill.h: the drills a hole can be drilled with.  The ANSI/ASME
 * B94.11M number drills #1 to #80, and metric twist drills (ISO 235) in
 * 0.1 mm steps from 0.1 mm to 15.5 mm.  A hole stores a drill code; its
 * diameter always comes from here.
 *
 * Codes: 1-80 are the number drills (#40 is 40); 101-255 are the metric
 * drills, 100 + the diameter in tenths of a millimetre (2.5 mm is 125).
 * Every code fits the tool numbers of LinuxCNC and GRBL (at most 255), so
 * a code can be the tool number as it is. */
#ifndef PLENUM_DRILL_H
#define PLENUM_DRILL_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PLENUM_DRILL_MIN 1  /* the largest number drill, 0.2280 in */
#define PLENUM_DRILL_MAX 80 /* the smallest, 0.0135 in */
#define PLENUM_DRILL_METRIC_BASE 100 /* code of a metric drill: base + tenths of a mm */
#define PLENUM_DRILL_METRIC_MIN 101  /* 0.1 mm */
#define PLENUM_DRILL_METRIC_MAX 255  /* 15.5 mm */
#define PLENUM_DRILL_CODE_MAX 255
#define PLENUM_DRILL_NAME_MAX 16     /* room for any name plenum_drill_name writes */

/* Is code a number drill (1-80), a metric drill (101-255), either? */
int plenum_drill_is_number(int code);
int plenum_drill_is_metric(int code);
int plenum_drill_is_known(int code);
/* Diameter of drill code in inches, or 0 when the code is unknown. */
double plenum_drill_inches(int code);
/* Diameter of drill code in metres, or 0 when the code is unknown. */
double plenum_drill_diameter(int code);
/* The drill's name as a user types it: "#32", "2.5mm"; "#97" for an
 * unknown code.  Writes at most size bytes (PLENUM_DRILL_NAME_MAX is
 * enough) and returns buf. */
char *plenum_drill_name(char *buf, size_t size, int code);
/* Parses "#32" or "32" (a number drill) or "2.5mm" (a metric drill, a
 * multiple of 0.1 mm) into a code.  Returns 0 or PLENUM_EINPUT with a
 * message that names the nearest drills. */
int plenum_drill_parse(int *out, const char *text);
/* The number drill whose diameter is nearest to diameter_m; *distance_m
 * gets the absolute difference (may be NULL).  Only number drills between
 * from and to (inclusive, in either order) are considered. */
int plenum_drill_nearest(double diameter_m, int from, int to, double *distance_m);
/* The two number drills nearest to diameter_m over the whole table. */
void plenum_drill_two_nearest(double diameter_m, int *first, int *second);

/* A set of drills: the drills a maker owns, the drills a design allows.
 * A plain struct: codes ascending, each once. */
typedef struct {
	size_t count;
	int code[PLENUM_DRILL_CODE_MAX]; /* ascending; count of them are used */
} plenum_drill_set;

/* Empties s. */
void plenum_drill_set_clear(plenum_drill_set *s);
/* Adds a known code (nothing happens if it is there already); returns 0
 * or PLENUM_EINPUT for an unknown code. */
int plenum_drill_set_add(plenum_drill_set *s, int code);
/* Every number drill between from and to, inclusive, in either order. */
int plenum_drill_set_add_range(plenum_drill_set *s, int from, int to);
int plenum_drill_set_contains(const plenum_drill_set *s, int code);
/* Parses a list of drills and ranges separated by commas: "#40,#35,#30",
 * "#40-#25", "2.0mm-3.0mm,#30" (a range holds every drill of its kind
 * between its ends).  s is replaced only when the whole list parses.
 * Returns 0 or PLENUM_EINPUT saying which item is wrong. */
int plenum_drill_set_parse(plenum_drill_set *s, const char *text);
/* Writes s the way plenum_drill_set_parse reads it, runs of three or more
 * neighbouring drills of a kind as a range, number drills smallest first
 * ("#40-#25", "#40,#35,2.5mm").  Returns 0, or PLENUM_EINPUT when the text
 * does not fit in size bytes (1024 always holds a full set). */
int plenum_drill_set_format(char *buf, size_t size, const plenum_drill_set *s);
/* The drill of s whose diameter is nearest diameter_m, *distance_m the
 * difference (may be NULL); 0 for an empty set. */
int plenum_drill_set_nearest(const plenum_drill_set *s, double diameter_m, double *distance_m);
/* The drills of s sorted by diameter, smallest first, into out (room for
 * s->count); returns the count. */
size_t plenum_drill_set_by_diameter(const plenum_drill_set *s, int *out);

#ifdef __cplusplus
}
#endif
#endif
