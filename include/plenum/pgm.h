/* plenum/pgm.h: grayscale images and the PGM format of netpbm (P5 binary
 * and P2 plain, maxval up to 65535), the frames `plenum track` reads
 * (src/track/pgm.c). */
#ifndef PLENUM_PGM_H
#define PLENUM_PGM_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A grayscale image; the caller owns pixels and frees them with
 * plenum_image_free.  An image passed to a reader again is reused. */
typedef struct {
	size_t width;      /* pixels */
	size_t height;     /* pixels */
	unsigned maxval;   /* the largest sample value, 1..65535 */
	uint16_t *pixels;  /* width * height samples, row by row from the top */
	size_t cap;        /* samples allocated */
} plenum_image;
#define PLENUM_IMAGE_INIT {.width = 0, .height = 0, .maxval = 0, .pixels = NULL, .cap = 0}

/* Sizes pixels for width x height (contents undefined). */
int plenum_image_resize(plenum_image *img, size_t width, size_t height, unsigned maxval);
void plenum_image_free(plenum_image *img);

/* Frames larger than these are refused from their header, before anything
 * is allocated. */
typedef struct {
	size_t max_width;  /* pixels, 16384 */
	size_t max_height; /* pixels, 16384 */
	size_t max_pixels; /* width * height, 2^25 (8K video is 7680 x 4320) */
} plenum_pgm_limits;
#define PLENUM_PGM_LIMITS_INIT {.max_width = 16384, .max_height = 16384, .max_pixels = (size_t)1 << 25}

/* Reads the next image of a stream of concatenated PGM images (what
 * `ffmpeg -f image2pipe -c:v pgm -` writes; a single .pgm file is a stream of
 * one) into out.  Returns 0 when an image was read, 1 at the end of the
 * stream (only whitespace left), or PLENUM_EINPUT with the reason (not a PGM,
 * a colour PPM, a bad header, too large, truncated, a sample above maxval).
 * lim may be NULL for the defaults.  After an error the stream position is
 * unspecified. */
int plenum_pgm_read(plenum_image *out, FILE *f, const plenum_pgm_limits *lim);
/* The same over memory: parses the image at data[0..len) and sets *used to
 * the bytes it took (so the next image starts at data + *used).  A raster
 * shorter than its header says is refused before anything is allocated. */
int plenum_pgm_parse(plenum_image *out, const void *data, size_t len, size_t *used,
                     const plenum_pgm_limits *lim);
/* Appends img as PGM: binary P5 (plain == 0) or plain text P2. */
int plenum_pgm_write(plenum_buf *out, const plenum_image *img, int plain);

#ifdef __cplusplus
}
#endif
#endif
