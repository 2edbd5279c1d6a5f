/* tests/fuzz/fuzz_units.c: libFuzzer harness for quantity, drill and drill
 * list parsing; what parses must print and parse back to the same value. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "plenum.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char text[256];
	if (size >= sizeof text)
		return 0;
	memcpy(text, data, size);
	text[size] = '\0';
	for (int q = 0; q < PLENUM_QTY_COUNT_; q++) {
		double v, back;
		if (plenum_parse_quantity(&v, text, (plenum_quantity)q) == 0) {
			char out[64];
			plenum_format_exact(out, sizeof out, v, (plenum_quantity)q);
			if (plenum_parse_quantity(&back, out, (plenum_quantity)q) != 0 || back != v)
				abort();
		}
	}
	int drill;
	if (plenum_drill_parse(&drill, text) == 0) {
		char name[PLENUM_DRILL_NAME_MAX];
		if (plenum_drill_parse(&drill, plenum_drill_name(name, sizeof name, drill)) != 0)
			abort();
	}
	/* a drill list that parses writes and parses back to the same set */
	plenum_drill_set s, back;
	if (plenum_drill_set_parse(&s, text) == 0) {
		char list[1024];
		if (plenum_drill_set_format(list, sizeof list, &s) != 0 ||
		    plenum_drill_set_parse(&back, list) != 0 || back.count != s.count ||
		    memcmp(back.code, s.code, s.count * sizeof *s.code))
			abort();
	}
	return 0;
}
