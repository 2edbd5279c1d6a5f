/* tests/fuzz/fuzz_study_xml.c: libFuzzer harness for the study spec reader
 * and, on what it accepts, the cells' names, designs and fingerprints. */
#include <stdint.h>
#include <stddef.h>
#include "plenum.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	plenum_design base;
	plenum_design_init(&base);
	plenum_study_load_options lo = PLENUM_STUDY_LOAD_OPTIONS_INIT;
	lo.base = &base;
	plenum_study *s = NULL;
	if (plenum_study_parse(&s, (const char *)data, size, "fuzz.xml", NULL, &lo) == 0) {
		size_t n = plenum_study_cell_count(s);
		for (size_t c = 0; c < n && c < 64; c++) {
			char name[512];
			plenum_design d;
			plenum_study_cell_name(s, c, name, sizeof name);
			if (plenum_study_cell_design(&d, s, c) == 0)
				plenum_study_cell_fingerprint(s, c);
			plenum_design_free(&d);
		}
	}
	plenum_study_free(s);
	plenum_design_free(&base);
	return 0;
}
