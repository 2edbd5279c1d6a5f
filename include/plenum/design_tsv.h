/* plenum/design_tsv.h: the paper's tab-separated hole file
 * (src/design/design_tsv.c). */
#ifndef PLENUM_DESIGN_TSV_H
#define PLENUM_DESIGN_TSV_H

#include <stddef.h>
#include "common.h"
#include "design.h"
#include "design_read.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Reads the paper's hole file (x, y, diameter in metres a line) into out,
 * the rest from opts->base; name is used in messages. */
int plenum_design_parse_tsv(plenum_design *out, const char *data, size_t len,
                            const char *name, const plenum_load_options *opts);

/* The paper's hole file: x, y, ANSI diameter, in metres, one hole a line. */
int plenum_design_write_tsv(const plenum_design *d, plenum_buf *out);

#ifdef __cplusplus
}
#endif
#endif
