/* plenum/paper.h: the paper a page is printed on: letter, A4, A3, tabloid,
 * legal, or a size typed as WxH with units.  Sizes are portrait, in metres.
 *
 *     plenum_paper p;
 *     double w, h;
 *     if (plenum_paper_parse(&p, &w, &h, "210mmx297mm") == 0)
 *         ... w = 0.210, h = 0.297, p = PLENUM_PAPER_CUSTOM ...
 *
 * The template (template.h) and the report (report.h) take their paper from
 * here. */
#ifndef PLENUM_PAPER_H
#define PLENUM_PAPER_H

#include "common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Paper sizes (portrait).  PLENUM_PAPER_CUSTOM is a size typed as WxH. */
typedef enum {
	PLENUM_PAPER_LETTER,  /* "letter": 8.5 x 11 in */
	PLENUM_PAPER_A4,      /* "a4": 210 x 297 mm */
	PLENUM_PAPER_A3,      /* "a3": 297 x 420 mm */
	PLENUM_PAPER_TABLOID, /* "tabloid": 11 x 17 in */
	PLENUM_PAPER_LEGAL,   /* "legal": 8.5 x 14 in */
	PLENUM_PAPER_CUSTOM   /* "custom": width and height given */
} plenum_paper;
const char *plenum_paper_to_string(plenum_paper p);
/* Accepts the names above in any case (not "custom"). */
int plenum_paper_from_string(plenum_paper *out, const char *s);
/* Portrait size of a named paper, m.  Returns 0 or PLENUM_EINPUT (custom). */
int plenum_paper_size(plenum_paper p, double *width, double *height);
/* Each side of a custom size lies between these, m: 140 mm and 5 m. */
#define PLENUM_PAPER_SIDE_MIN (140 * 1e-3)
#define PLENUM_PAPER_SIDE_MAX 5.0
/* Parses a --paper value: a name, or WxH with units ("210mmx297mm",
 * "8.5x11in": a unit on the height alone applies to both).  A custom size
 * must lie between PLENUM_PAPER_SIDE_MIN and _MAX on each side. */
int plenum_paper_parse(plenum_paper *paper, double *width, double *height, const char *text);

#ifdef __cplusplus
}
#endif
#endif
