/* src/draw/paper.c: the paper sizes a page is printed on (include/plenum/paper.h):
 * the named ones and a WxH size typed with units, for the template and the
 * report. */
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include "plenum/paper.h"
#include "plenum/units.h"
#include "util/names_internal.h"

static const struct {
	const char *name;
	double w, h;
} papers[] = {
	[PLENUM_PAPER_LETTER] = {"letter", 8.5 * PLENUM_INCH, 11 * PLENUM_INCH},
	[PLENUM_PAPER_A4] = {"a4", 0.210, 0.297},
	[PLENUM_PAPER_A3] = {"a3", 0.297, 0.420},
	[PLENUM_PAPER_TABLOID] = {"tabloid", 11 * PLENUM_INCH, 17 * PLENUM_INCH},
	[PLENUM_PAPER_LEGAL] = {"legal", 8.5 * PLENUM_INCH, 14 * PLENUM_INCH},
	[PLENUM_PAPER_CUSTOM] = {"custom", 0, 0},
};

const char *plenum_paper_to_string(plenum_paper p)
{
	return PLENUM_NAME_OF_(papers, (int)p, "unknown");
}

int plenum_paper_from_string(plenum_paper *out, const char *s)
{
	/* "custom" is a size typed as WxH, not a name to type. */
	int p = plenum_name_index_(papers, sizeof *papers, PLENUM_PAPER_CUSTOM, s, PLENUM_NAME_ANY_CASE);
	if (p >= 0) {
		*out = (plenum_paper)p;
		return 0;
	}
	return plenum_error(PLENUM_EINPUT,
	                    "unknown paper '%s': use letter, a4, a3, tabloid, legal or WxH "
	                    "(for example 8.5x11in or 210mmx297mm)", s ? s : "");
}

int plenum_paper_size(plenum_paper p, double *width, double *height)
{
	if ((unsigned)p >= PLENUM_PAPER_CUSTOM)
		return plenum_error(PLENUM_EINPUT, "a custom paper has no fixed size");
	*width = papers[p].w;
	*height = papers[p].h;
	return 0;
}

int plenum_paper_parse(plenum_paper *paper, double *width, double *height, const char *text)
{
	plenum_paper p = PLENUM_PAPER_CUSTOM;
	if (!text || !*text)
		return plenum_error(PLENUM_EINPUT, "empty paper size");
	if (plenum_paper_from_string(&p, text) == 0) {
		*paper = p;
		return plenum_paper_size(p, width, height);
	}
	const char *x = NULL;
	for (const char *c = text; *c; c++)
		if (*c == 'x' || *c == 'X') {
			if (x)
				return plenum_paper_from_string(&p, text);
			x = c;
		}
	if (!x || x == text || !x[1])
		return plenum_paper_from_string(&p, text);
	char left[64], right[64];
	size_t nl = (size_t)(x - text), nr = strlen(x + 1);
	if (nl >= sizeof left || nr >= sizeof right)
		return plenum_error(PLENUM_EINPUT, "paper size '%s' is too long", text);
	memcpy(left, text, nl);
	left[nl] = '\0';
	memcpy(right, x + 1, nr + 1);
	double w, h, bare;
	/* plenum_error_prefix, not plenum_error(..., plenum_error_message()):
	 * formatting the last error into itself garbles it */
	if (plenum_parse_quantity(&h, right, PLENUM_QTY_LENGTH) < 0) {
		plenum_error_prefix("paper height '%s'", right);
		return PLENUM_EINPUT;
	}
	if (plenum_parse_number(&bare, left) == 0) {
		/* "8.5x11in": the height's unit serves both */
		const char *u = right + nr;
		while (u > right && ((u[-1] >= 'a' && u[-1] <= 'z') || (u[-1] >= 'A' && u[-1] <= 'Z')))
			u--;
		char joined[140];
		snprintf(joined, sizeof joined, "%s%s", left, u);
		if (plenum_parse_quantity(&w, joined, PLENUM_QTY_LENGTH) < 0) {
			plenum_error_prefix("paper width '%s'", left);
			return PLENUM_EINPUT;
		}
	} else if (plenum_parse_quantity(&w, left, PLENUM_QTY_LENGTH) < 0) {
		plenum_error_prefix("paper width '%s'", left);
		return PLENUM_EINPUT;
	}
	if (!(w >= PLENUM_PAPER_SIDE_MIN && w <= PLENUM_PAPER_SIDE_MAX && h >= PLENUM_PAPER_SIDE_MIN && h <= PLENUM_PAPER_SIDE_MAX))
		return plenum_error(PLENUM_EINPUT, "paper size '%s': each side must lie between 140 mm and 5 m",
		                    text);
	*paper = PLENUM_PAPER_CUSTOM;
	*width = w;
	*height = h;
	return 0;
}
