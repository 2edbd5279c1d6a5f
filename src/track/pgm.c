/* src/track/pgm.c: reading and writing grayscale netpbm images (PGM, P5 binary and
 * P2 plain, maxval up to 65535, netpbm's pgm(5)), one at a time from a stream
 * of concatenated images such as ffmpeg's image2pipe writes. */
#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "plenum/pgm.h"

int plenum_image_resize(plenum_image *img, size_t width, size_t height, unsigned maxval)
{
	if (!width || !height || width > SIZE_MAX / sizeof(uint16_t) / height)
		return plenum_error(PLENUM_EINPUT, "image size %zu x %zu is impossible", width, height);
	size_t n = width * height;
	if (n > img->cap) {
		uint16_t *p = realloc(img->pixels, n * sizeof *p);
		if (!p)
			return plenum_error(PLENUM_ENOMEM, "out of memory for a %zu x %zu image", width, height);
		img->pixels = p;
		img->cap = n;
	}
	img->width = width;
	img->height = height;
	img->maxval = maxval;
	return 0;
}

void plenum_image_free(plenum_image *img)
{
	if (!img)
		return;
	free(img->pixels);
	img->pixels = NULL;
	img->width = img->height = img->cap = 0;
	img->maxval = 0;
}

/* Where the bytes come from: a FILE or memory. */
typedef struct {
	FILE *f;
	const unsigned char *p;
	size_t len, pos;
	int peeked; /* a byte pushed back, or EOF - 1 for none */
} source;

#define NO_PEEK (EOF - 1)

static int src_getc(source *s)
{
	if (s->peeked != NO_PEEK) {
		int c = s->peeked;
		s->peeked = NO_PEEK;
		return c;
	}
	if (s->f)
		return getc_unlocked(s->f);
	return s->pos < s->len ? s->p[s->pos++] : EOF;
}

static void src_ungetc(source *s, int c)
{
	s->peeked = c;
}

static size_t src_read(source *s, void *buf, size_t n)
{
	size_t got = 0;
	unsigned char *b = buf;
	if (n && s->peeked != NO_PEEK) {
		if (s->peeked == EOF)
			return 0;
		b[got++] = (unsigned char)s->peeked;
		s->peeked = NO_PEEK;
	}
	if (s->f)
		return got + fread(b + got, 1, n - got, s->f);
	size_t avail = s->len - s->pos;
	size_t take = n - got < avail ? n - got : avail;
	memcpy(b + got, s->p + s->pos, take);
	s->pos += take;
	return got + take;
}

/* Bytes left in the source, or -1 when it cannot be known (a pipe). */
static long long src_remaining(source *s)
{
	long long extra = s->peeked != NO_PEEK && s->peeked != EOF ? 1 : 0;
	if (!s->f)
		return (long long)(s->len - s->pos) + extra;
	struct stat st;
	if (fstat(fileno(s->f), &st) != 0 || !S_ISREG(st.st_mode))
		return -1;
	off_t at = ftello(s->f);
	if (at < 0)
		return -1;
	return (long long)st.st_size - (long long)at + extra;
}

static int is_space(int c)
{
	return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/* Skips whitespace and '#' comments (to the end of the line) in a header;
 * returns the first other byte or EOF. */
static int skip_blank(source *s)
{
	int c = src_getc(s);
	for (;;) {
		if (c == '#') {
			while (c != '\n' && c != '\r' && c != EOF)
				c = src_getc(s);
		} else if (is_space(c)) {
			c = src_getc(s);
		} else {
			return c;
		}
	}
}

/* A header field: a decimal number after blanks, ending at whitespace (which
 * is consumed; the P5 raster starts right after it). */
static int header_number(source *s, const char *what, unsigned long long *out)
{
	int c = skip_blank(s);
	if (c == EOF)
		return plenum_error(PLENUM_EINPUT, "truncated header: the file ends before the %s", what);
	if (c < '0' || c > '9')
		return plenum_error(PLENUM_EINPUT, "bad header: the %s is not a number (found '%c')",
		                    what, c >= 32 && c < 127 ? c : '?');
	unsigned long long v = 0;
	int digits = 0;
	while (c >= '0' && c <= '9') {
		if (++digits > 12)
			return plenum_error(PLENUM_EINPUT, "bad header: the %s has more than 12 digits", what);
		v = v * 10 + (unsigned long long)(c - '0');
		c = src_getc(s);
	}
	if (c == EOF)
		return plenum_error(PLENUM_EINPUT, "truncated header: the file ends after the %s", what);
	if (!is_space(c))
		return plenum_error(PLENUM_EINPUT, "bad header: the %s %llu is followed by '%c', not whitespace",
		                    what, v, c >= 32 && c < 127 ? c : '?');
	*out = v;
	return 0;
}

static int read_plain(plenum_image *out, source *s)
{
	size_t n = out->width * out->height;
	for (size_t i = 0; i < n; i++) {
		int c = skip_blank(s);
		if (c == EOF)
			return plenum_error(PLENUM_EINPUT, "truncated raster: %zu of %zu samples", i, n);
		if (c < '0' || c > '9')
			return plenum_error(PLENUM_EINPUT, "bad sample at x %zu, y %zu: '%c' is not a digit",
			                    i % out->width, i / out->width, c >= 32 && c < 127 ? c : '?');
		unsigned long v = 0;
		while (c >= '0' && c <= '9') {
			v = v * 10 + (unsigned long)(c - '0');
			if (v > out->maxval)
				return plenum_error(PLENUM_EINPUT, "sample at x %zu, y %zu exceeds maxval %u",
				                    i % out->width, i / out->width, out->maxval);
			c = src_getc(s);
		}
		if (c != EOF && !is_space(c) && c != '#')
			return plenum_error(PLENUM_EINPUT, "bad sample at x %zu, y %zu: '%c' after the digits",
			                    i % out->width, i / out->width, c >= 32 && c < 127 ? c : '?');
		if (c == '#')
			src_ungetc(s, c);
		out->pixels[i] = (uint16_t)v;
	}
	return 0;
}

static int read_binary(plenum_image *out, source *s)
{
	size_t n = out->width * out->height;
	int wide = out->maxval > 255;
	size_t bytes = wide ? 2 * n : n;
	/* In blocks through a small buffer, so that widening the samples is a
	 * plain loop over separate arrays. */
	unsigned char chunk[8192];
	size_t done = 0, at = 0;
	while (done < bytes) {
		size_t want = bytes - done < sizeof chunk ? bytes - done : sizeof chunk;
		size_t got = src_read(s, chunk, want);
		if (got < want)
			return plenum_error(PLENUM_EINPUT, "truncated raster: %zu of %zu bytes", done + got, bytes);
		if (wide) {
			/* Big-endian, as pgm(5) says. */
			for (size_t i = 0; i < want / 2; i++)
				out->pixels[at + i] = (uint16_t)((unsigned)chunk[2 * i] << 8 | chunk[2 * i + 1]);
			at += want / 2;
		} else {
			for (size_t i = 0; i < want; i++)
				out->pixels[at + i] = chunk[i];
			at += want;
		}
		done += want;
	}
	if ((wide && out->maxval < 65535) || (!wide && out->maxval < 255))
		for (size_t i = 0; i < n; i++)
			if (out->pixels[i] > out->maxval)
				return plenum_error(PLENUM_EINPUT, "sample at x %zu, y %zu exceeds maxval %u",
				                    i % out->width, i / out->width, out->maxval);
	return 0;
}

static int read_image(plenum_image *out, source *s, const plenum_pgm_limits *lim)
{
	plenum_pgm_limits dl = PLENUM_PGM_LIMITS_INIT;
	if (!lim)
		lim = &dl;
	int c = src_getc(s);
	while (is_space(c))
		c = src_getc(s);
	if (c == EOF)
		return 1;
	int c2 = src_getc(s);
	if (c != 'P' || c2 < '1' || c2 > '7') {
		if (c == 0x89 && c2 == 'P')
			return plenum_error(PLENUM_EINPUT, "not a PGM image but a PNG; extract frames with "
			                    "ffmpeg -vf format=gray -c:v pgm");
		return plenum_error(PLENUM_EINPUT, "not a PGM image: it starts with byte 0x%02x, not \"P5\" or \"P2\"",
		                    (unsigned)c & 0xff);
	}
	if (c2 == '3' || c2 == '6')
		return plenum_error(PLENUM_EINPUT, "a colour PPM (P%c), not a grayscale PGM; convert with "
		                    "ffmpeg -vf format=gray", c2);
	if (c2 == '1' || c2 == '4')
		return plenum_error(PLENUM_EINPUT, "a bitmap PBM (P%c), not a grayscale PGM", c2);
	if (c2 == '7')
		return plenum_error(PLENUM_EINPUT, "a PAM (P7), not a PGM; write P5 frames (ffmpeg -c:v pgm)");
	int plain = c2 == '2';
	int c3 = src_getc(s);
	if (!is_space(c3) && c3 != '#')
		return plenum_error(PLENUM_EINPUT, "bad header: \"P%c\" is followed by '%c'", c2,
		                    c3 >= 32 && c3 < 127 ? c3 : '?');
	src_ungetc(s, c3);

	unsigned long long w, h, maxval;
	int rc;
	if ((rc = header_number(s, "width", &w)) < 0 || (rc = header_number(s, "height", &h)) < 0)
		return rc;
	/* Bounded before anything is allocated or read. */
	if (!w || !h)
		return plenum_error(PLENUM_EINPUT, "bad header: a %llu x %llu image has no pixels", w, h);
	if (w > lim->max_width || h > lim->max_height || w * h > lim->max_pixels)
		return plenum_error(PLENUM_EINPUT, "a %llu x %llu image is larger than allowed "
		                    "(at most %zu x %zu and %zu pixels)", w, h, lim->max_width,
		                    lim->max_height, lim->max_pixels);
	if ((rc = header_number(s, "maxval", &maxval)) < 0)
		return rc;
	if (maxval < 1 || maxval > 65535)
		return plenum_error(PLENUM_EINPUT, "bad header: maxval %llu is outside 1..65535", maxval);
	if (!plain) {
		unsigned long long bytes = w * h * (maxval > 255 ? 2 : 1);
		long long left = src_remaining(s);
		if (left >= 0 && (unsigned long long)left < bytes)
			return plenum_error(PLENUM_EINPUT, "truncated raster: %lld of %llu bytes", left, bytes);
	} else {
		/* A plain sample takes at least two bytes (a digit and a space),
		 * the last one at least one. */
		long long left = src_remaining(s);
		if (left >= 0 && (unsigned long long)left < 2 * w * h - 1)
			return plenum_error(PLENUM_EINPUT, "truncated raster: %lld bytes cannot hold %llu samples",
			                    left, w * h);
	}
	if ((rc = plenum_image_resize(out, (size_t)w, (size_t)h, (unsigned)maxval)) < 0)
		return rc;
	return plain ? read_plain(out, s) : read_binary(out, s);
}

int plenum_pgm_read(plenum_image *out, FILE *f, const plenum_pgm_limits *lim)
{
	source s = {f, NULL, 0, 0, NO_PEEK};
	flockfile(f);
	int rc = read_image(out, &s, lim);
	if (s.peeked != NO_PEEK && s.peeked != EOF)
		ungetc(s.peeked, f);
	funlockfile(f);
	if (rc != 0 && ferror(f))
		rc = plenum_error(PLENUM_EIO, "read error: %s", strerror(errno));
	return rc;
}

int plenum_pgm_parse(plenum_image *out, const void *data, size_t len, size_t *used,
                     const plenum_pgm_limits *lim)
{
	source s = {NULL, data, data ? len : 0, 0, NO_PEEK};
	int rc = read_image(out, &s, lim);
	if (s.peeked != NO_PEEK && s.peeked != EOF)
		s.pos--;
	if (used)
		*used = s.pos;
	return rc;
}

int plenum_pgm_write(plenum_buf *out, const plenum_image *img, int plain)
{
	int rc;
	if (!img->pixels || !img->width || !img->height || img->maxval < 1 || img->maxval > 65535)
		return plenum_error(PLENUM_EINPUT, "cannot write an empty image or one with maxval %u", img->maxval);
	if ((rc = plenum_buf_printf(out, "P%c\n%zu %zu\n%u\n", plain ? '2' : '5', img->width,
	                            img->height, img->maxval)) < 0)
		return rc;
	size_t n = img->width * img->height;
	if (plain) {
		for (size_t y = 0; y < img->height; y++) {
			for (size_t x = 0; x < img->width; x++)
				if ((rc = plenum_buf_printf(out, x ? " %u" : "%u",
				                            (unsigned)img->pixels[y * img->width + x])) < 0)
					return rc;
			if ((rc = plenum_buf_puts(out, "\n")) < 0)
				return rc;
		}
		return 0;
	}
	int wide = img->maxval > 255;
	unsigned char chunk[4096];
	size_t k = 0;
	for (size_t i = 0; i < n; i++) {
		unsigned v = img->pixels[i];
		if (wide)
			chunk[k++] = (unsigned char)(v >> 8);
		chunk[k++] = (unsigned char)(v & 0xff);
		if (k >= sizeof chunk - 2) {
			if ((rc = plenum_buf_append(out, chunk, k)) < 0)
				return rc;
			k = 0;
		}
	}
	return k ? plenum_buf_append(out, chunk, k) : 0;
}
