/* src/track/track.c: the pendulum tip in each video frame (the paper's "Machine
 * Vision Data Collection"): a tiled median background after SExtractor
 * (Bertin and Arnouts 1996, A&AS 117, 393), 8-connected blobs above a noise
 * threshold, and an iterated windowed centroid; then the run's rest position
 * and the offsets from it. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "plenum/track.h"
#include "util/names_internal.h"

#define PI 3.14159265358979323846

/* ---- names ---- */

static const char *const status_names[] = {"ok", "missing:no-blob", "missing:reflection", "missing:edge"};
static const char *const axes_names[] = {"image", "plenum"};
static const char *const camera_names[] = {"below", "above"};
static const char *const direction_names[] = {"+y", "-y", "+x", "-x"};

const char *plenum_track_status_to_string(plenum_track_status s)
{
	return PLENUM_NAME_OF_(status_names, s, "unknown");
}

int plenum_track_status_from_string(plenum_track_status *out, const char *s)
{
	int i = PLENUM_NAME_INDEX_(status_names, s, PLENUM_NAME_EXACT);
	if (i < 0)
		return plenum_error(PLENUM_EINPUT, "unknown track status '%s' (ok, missing:no-blob, "
		                    "missing:reflection, missing:edge)", s ? s : "");
	*out = (plenum_track_status)i;
	return 0;
}

const char *plenum_track_axes_to_string(plenum_track_axes a)
{
	return PLENUM_NAME_OF_(axes_names, a, "unknown");
}

int plenum_track_axes_from_string(plenum_track_axes *out, const char *s)
{
	int i = PLENUM_NAME_INDEX_(axes_names, s, PLENUM_NAME_EXACT);
	if (i < 0)
		return plenum_error(PLENUM_EINPUT, "unknown axes '%s' (image, plenum)", s ? s : "");
	*out = (plenum_track_axes)i;
	return 0;
}

const char *plenum_camera_view_to_string(plenum_camera_view v)
{
	return PLENUM_NAME_OF_(camera_names, v, "unknown");
}

int plenum_camera_view_from_string(plenum_camera_view *out, const char *s)
{
	int i = PLENUM_NAME_INDEX_(camera_names, s, PLENUM_NAME_EXACT);
	if (i < 0)
		return plenum_error(PLENUM_EINPUT, "unknown camera view '%s' (below, above)", s ? s : "");
	*out = (plenum_camera_view)i;
	return 0;
}

const char *plenum_direction_to_string(plenum_direction d)
{
	return PLENUM_NAME_OF_(direction_names, d, "unknown");
}

int plenum_direction_from_string(plenum_direction *out, const char *s)
{
	int i = PLENUM_NAME_INDEX_(direction_names, s, PLENUM_NAME_EXACT);
	if (i < 0)
		return plenum_error(PLENUM_EINPUT, "unknown direction '%s' (+y, -y, +x, -x)", s ? s : "");
	*out = (plenum_direction)i;
	return 0;
}

/* ---- the per-frame engine ---- */

typedef struct {
	size_t area;
	double flux;          /* levels * px */
	double sx, sy;        /* flux-weighted coordinate sums */
	double peak;
	size_t x0, x1, y0, y1; /* bounding box, image coordinates */
} blob;

struct plenum_tracker {
	plenum_track_options opt;
	/* The region and the mesh the buffers below are sized for. */
	size_t rx, ry, rw, rh, nx, ny;
	float *mesh;       /* ny * nx tile backgrounds, levels */
	float *sigma;      /* ny * nx tile noise, levels */
	float *scratch;    /* ny * nx, for medians */
	float *tcx, *tcy;  /* tile centres, image coordinates */
	uint16_t *samples;
	size_t nsamples_cap;
	uint32_t *col0, *col1; float *colf; /* bilinear nodes and weight per column */
	uint32_t *row0, *row1; float *rowf; /* the same per row */
	uint32_t *label;   /* rw * rh, 0 between frames */
	uint32_t *touched; /* region indices labelled in this frame */
	size_t ntouched, touched_cap;
	uint32_t *stack;
	size_t stack_cap;
	blob *blobs;
	size_t nblobs, blobs_cap;
	double *wx;        /* window weights along a row */
	size_t wx_cap;
};

static int check_options(const plenum_track_options *o)
{
	if (!(o->threshold >= 0) || !isfinite(o->threshold))
		return plenum_error(PLENUM_EINPUT, "threshold %g must be a finite number of levels, at least 0 (0 = auto)",
		                    o->threshold);
	if (!(o->threshold_sigmas > 0) || !isfinite(o->threshold_sigmas))
		return plenum_error(PLENUM_EINPUT, "auto threshold of %g noise sigmas must be positive",
		                    o->threshold_sigmas);
	if (!(o->reflection_ratio > 0 && o->reflection_ratio <= 1))
		return plenum_error(PLENUM_EINPUT, "reflection ratio %g must be in (0, 1]", o->reflection_ratio);
	if (o->min_area < 1)
		return plenum_error(PLENUM_EINPUT, "minimum blob area must be at least 1 pixel");
	if (o->tile < 4 || o->tile > 4096)
		return plenum_error(PLENUM_EINPUT, "background tile of %zu pixels is outside 4..4096", o->tile);
	if ((o->roi_w == 0) != (o->roi_h == 0))
		return plenum_error(PLENUM_EINPUT, "a region needs both a width and a height");
	return 0;
}

int plenum_tracker_new(plenum_tracker **out, const plenum_track_options *opt)
{
	plenum_track_options d = PLENUM_TRACK_OPTIONS_INIT;
	int rc;
	*out = NULL;
	if (!opt)
		opt = &d;
	if ((rc = check_options(opt)) < 0)
		return rc;
	plenum_tracker *t = calloc(1, sizeof *t);
	if (!t)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	t->opt = *opt;
	*out = t;
	return 0;
}

static void free_buffers(plenum_tracker *t)
{
	free(t->mesh);
	free(t->sigma);
	free(t->scratch);
	free(t->tcx);
	free(t->tcy);
	free(t->samples);
	free(t->col0);
	free(t->col1);
	free(t->colf);
	free(t->row0);
	free(t->row1);
	free(t->rowf);
	free(t->label);
	free(t->touched);
	free(t->stack);
	t->mesh = t->sigma = t->scratch = t->tcx = t->tcy = t->colf = t->rowf = NULL;
	t->samples = NULL;
	t->col0 = t->col1 = t->row0 = t->row1 = t->label = t->touched = t->stack = NULL;
	t->nsamples_cap = t->touched_cap = t->stack_cap = 0;
	t->rw = t->rh = 0;
}

void plenum_tracker_free(plenum_tracker *t)
{
	if (!t)
		return;
	free_buffers(t);
	free(t->blobs);
	free(t->wx);
	free(t);
}

/* Tile boundary i of n over a span of len pixels starting at 0. */
static size_t tile_edge(size_t i, size_t n, size_t len)
{
	return (size_t)((unsigned long long)i * len / n);
}

/* For each pixel position of a span, the two mesh nodes and the weight of
 * the second (outside the first and last centres the line is extended, so a
 * gradient continues to the border). */
static void axis_nodes(uint32_t *n0, uint32_t *n1, float *f, const float *centre, size_t n,
                       size_t start, size_t len)
{
	for (size_t p = 0; p < len; p++) {
		if (n == 1) {
			n0[p] = n1[p] = 0;
			f[p] = 0;
			continue;
		}
		float x = (float)(start + p);
		size_t i = 0;
		while (i + 2 < n && centre[i + 1] <= x)
			i++;
		n0[p] = (uint32_t)i;
		n1[p] = (uint32_t)(i + 1);
		f[p] = (x - centre[i]) / (centre[i + 1] - centre[i]);
	}
}

/* Sizes the buffers for a region of rw x rh at (rx, ry). */
static int setup(plenum_tracker *t, size_t rx, size_t ry, size_t rw, size_t rh)
{
	if (t->rw == rw && t->rh == rh && t->rx == rx && t->ry == ry)
		return 0;
	free_buffers(t);
	if ((unsigned long long)rw * rh > 0x7fffffffULL)
		return plenum_error(PLENUM_EINPUT, "a region of %zu x %zu pixels is too large to track", rw, rh);
	size_t tile = t->opt.tile;
	size_t nx = rw / tile ? rw / tile : 1, ny = rh / tile ? rh / tile : 1;
	size_t cells = nx * ny, px = rw * rh;
	size_t tw = (rw + nx - 1) / nx, th = (rh + ny - 1) / ny;
	t->mesh = malloc(cells * sizeof *t->mesh);
	t->sigma = malloc(cells * sizeof *t->sigma);
	t->scratch = malloc(cells * sizeof *t->scratch);
	t->tcx = malloc(nx * sizeof *t->tcx);
	t->tcy = malloc(ny * sizeof *t->tcy);
	t->nsamples_cap = tw * th;
	t->samples = malloc(t->nsamples_cap * sizeof *t->samples);
	t->col0 = malloc(rw * sizeof *t->col0);
	t->col1 = malloc(rw * sizeof *t->col1);
	t->colf = malloc(rw * sizeof *t->colf);
	t->row0 = malloc(rh * sizeof *t->row0);
	t->row1 = malloc(rh * sizeof *t->row1);
	t->rowf = malloc(rh * sizeof *t->rowf);
	t->label = calloc(px, sizeof *t->label);
	if (!t->mesh || !t->sigma || !t->scratch || !t->tcx || !t->tcy || !t->samples || !t->col0 ||
	    !t->col1 || !t->colf || !t->row0 || !t->row1 || !t->rowf || !t->label) {
		free_buffers(t);
		return plenum_error(PLENUM_ENOMEM, "out of memory for a %zu x %zu region", rw, rh);
	}
	for (size_t i = 0; i < nx; i++)
		t->tcx[i] = (float)rx + (float)(tile_edge(i, nx, rw) + tile_edge(i + 1, nx, rw) - 1) / 2.0f;
	for (size_t j = 0; j < ny; j++)
		t->tcy[j] = (float)ry + (float)(tile_edge(j, ny, rh) + tile_edge(j + 1, ny, rh) - 1) / 2.0f;
	axis_nodes(t->col0, t->col1, t->colf, t->tcx, nx, rx, rw);
	axis_nodes(t->row0, t->row1, t->rowf, t->tcy, ny, ry, rh);
	t->rx = rx;
	t->ry = ry;
	t->rw = rw;
	t->rh = rh;
	t->nx = nx;
	t->ny = ny;
	return 0;
}

/* The k-th smallest of a[0..n) (0-based, k < n) by a radix selection over
 * the high and then the low byte: two passes and no data-dependent branches
 * to mispredict, unlike Hoare's selection. */
static uint16_t select_kth(const uint16_t *a, size_t n, size_t k)
{
	uint32_t h[256];
	size_t acc = 0;
	unsigned hi = 0, lo = 0;
	memset(h, 0, sizeof h);
	for (size_t i = 0; i < n; i++)
		h[a[i] >> 8]++;
	while (hi < 255 && acc + h[hi] <= k)
		acc += h[hi++];
	memset(h, 0, sizeof h);
	for (size_t i = 0; i < n; i++)
		h[a[i] & 0xff] += (unsigned)(a[i] >> 8) == hi;
	while (lo < 255 && acc + h[lo] <= k)
		acc += h[lo++];
	return (uint16_t)(hi << 8 | lo);
}

static int cmp_float(const void *a, const void *b)
{
	float x = *(const float *)a, y = *(const float *)b;
	return (x > y) - (x < y);
}

static float median_float(float *a, size_t n)
{
	qsort(a, n, sizeof *a, cmp_float);
	return n % 2 ? a[n / 2] : 0.5f * (a[n / 2 - 1] + a[n / 2]);
}

/* The background of each tile: the median of its samples (every other
 * pixel both ways).  Its noise comes later from the residuals below the
 * interpolated background, sigma^2 = 2 sum(r^2, r < 0) / n: half of a
 * distribution symmetric about the median lies below it, a bright spot
 * only ever adds to a pixel, and the interpolation takes out a gradient
 * that would otherwise widen the spread. */
static size_t tile_step(size_t x0, size_t x1, size_t y0, size_t y1)
{
	return x1 - x0 >= 8 && y1 - y0 >= 8 ? 2 : 1;
}

static void estimate_mesh(plenum_tracker *t, const plenum_image *img)
{
	const size_t w = img->width;
	for (size_t j = 0; j < t->ny; j++) {
		size_t y0 = t->ry + tile_edge(j, t->ny, t->rh), y1 = t->ry + tile_edge(j + 1, t->ny, t->rh);
		for (size_t i = 0; i < t->nx; i++) {
			size_t x0 = t->rx + tile_edge(i, t->nx, t->rw), x1 = t->rx + tile_edge(i + 1, t->nx, t->rw);
			size_t step = tile_step(x0, x1, y0, y1);
			size_t n = 0;
			for (size_t y = y0; y < y1; y += step) {
				const uint16_t *row = img->pixels + y * w;
				for (size_t x = x0; x < x1; x += step)
					t->samples[n++] = row[x];
			}
			t->mesh[j * t->nx + i] = (float)select_kth(t->samples, n, n / 2);
		}
	}
}

/* The node values of mesh column i interpolated to region row r; the one
 * formula that every background value goes through. */
static inline float node_at_row(const plenum_tracker *t, size_t i, size_t r)
{
	float a = t->mesh[t->row0[r] * t->nx + i], b = t->mesh[t->row1[r] * t->nx + i];
	return a + t->rowf[r] * (b - a);
}

static inline float bg_from_nodes(float a, float b, float f)
{
	return a + f * (b - a);
}

/* Background at region pixel (c, r). */
static inline float bg_at(const plenum_tracker *t, size_t c, size_t r)
{
	return bg_from_nodes(node_at_row(t, t->col0[c], r), node_at_row(t, t->col1[c], r), t->colf[c]);
}

static void estimate_noise(plenum_tracker *t, const plenum_image *img)
{
	const size_t w = img->width;
	for (size_t j = 0; j < t->ny; j++) {
		size_t y0 = tile_edge(j, t->ny, t->rh), y1 = tile_edge(j + 1, t->ny, t->rh);
		for (size_t i = 0; i < t->nx; i++) {
			size_t x0 = tile_edge(i, t->nx, t->rw), x1 = tile_edge(i + 1, t->nx, t->rw);
			/* Every fourth pixel both ways: the run's noise is the median
			 * over all the tiles, so each needs only a rough value. */
			size_t step = 2 * tile_step(x0, x1, y0, y1);
			double s2 = 0;
			size_t n = 0;
			for (size_t r = y0; r < y1; r += step) {
				const uint16_t *row = img->pixels + (t->ry + r) * w + t->rx;
				/* The nodes a tile's pixels interpolate between are its
				 * own and its neighbours'. */
				size_t ia = i ? i - 1 : 0, ib = i + 1 < t->nx ? i + 1 : i;
				float v[3];
				for (size_t q = ia; q <= ib; q++)
					v[q - ia] = node_at_row(t, q, r);
				float rs = 0;
				for (size_t c = x0; c < x1; c += step) {
					float e = (float)row[c] - bg_from_nodes(v[t->col0[c] - ia], v[t->col1[c] - ia], t->colf[c]);
					float neg = e * (float)(e < 0);
					rs += neg * neg;
					n++;
				}
				s2 += (double)rs;
			}
			t->sigma[j * t->nx + i] = n ? (float)sqrt(2.0 * s2 / (double)n) : 0.0f;
		}
	}
}

static int push(plenum_tracker *t, uint32_t idx)
{
	if (t->ntouched == t->touched_cap) {
		size_t cap = t->touched_cap ? 2 * t->touched_cap : 1024;
		uint32_t *p = realloc(t->touched, cap * sizeof *p);
		if (!p)
			return plenum_error(PLENUM_ENOMEM, "out of memory");
		t->touched = p;
		t->touched_cap = cap;
		/* The stack never holds more than the labelled pixels. */
		uint32_t *s = realloc(t->stack, cap * sizeof *s);
		if (!s)
			return plenum_error(PLENUM_ENOMEM, "out of memory");
		t->stack = s;
		t->stack_cap = cap;
	}
	t->touched[t->ntouched++] = idx;
	return 0;
}

/* Labels the 8-connected blob of pixels above the threshold that contains
 * the region pixel seed, and adds it to the blob list. */
static int flood(plenum_tracker *t, const plenum_image *img, uint32_t seed, float thr)
{
	int rc;
	if (t->nblobs == t->blobs_cap) {
		size_t cap = t->blobs_cap ? 2 * t->blobs_cap : 16;
		blob *p = realloc(t->blobs, cap * sizeof *p);
		if (!p)
			return plenum_error(PLENUM_ENOMEM, "out of memory");
		t->blobs = p;
		t->blobs_cap = cap;
	}
	uint32_t id = (uint32_t)t->nblobs + 1;
	blob b = {0, 0, 0, 0, 0, SIZE_MAX, 0, SIZE_MAX, 0};
	const size_t rw = t->rw, rh = t->rh, w = img->width;
	size_t top = 0;
	if ((rc = push(t, seed)) < 0)
		return rc;
	t->label[seed] = id;
	t->stack[top++] = seed;
	while (top) {
		uint32_t idx = t->stack[--top];
		size_t c = idx % rw, r = idx / rw;
		size_t x = t->rx + c, y = t->ry + r;
		double e = (double)((float)img->pixels[y * w + x] - bg_at(t, c, r));
		b.area++;
		b.flux += e;
		b.sx += e * (double)x;
		b.sy += e * (double)y;
		if (e > b.peak)
			b.peak = e;
		if (x < b.x0) b.x0 = x;
		if (x > b.x1) b.x1 = x;
		if (y < b.y0) b.y0 = y;
		if (y > b.y1) b.y1 = y;
		size_t ca = c ? c - 1 : 0, cb = c + 1 < rw ? c + 1 : c;
		size_t ra = r ? r - 1 : 0, rb = r + 1 < rh ? r + 1 : r;
		for (size_t rr = ra; rr <= rb; rr++)
			for (size_t cc = ca; cc <= cb; cc++) {
				uint32_t n = (uint32_t)(rr * rw + cc);
				if (t->label[n])
					continue;
				float v = (float)img->pixels[(t->ry + rr) * w + t->rx + cc];
				if (v - bg_at(t, cc, rr) > thr) {
					if ((rc = push(t, n)) < 0)
						return rc;
					t->label[n] = id;
					t->stack[top++] = n;
				}
			}
	}
	t->blobs[t->nblobs++] = b;
	return 0;
}

/* Background at a point of the region given in image coordinates, by the
 * same interpolation, for bounds; the search for the segment starts at
 * column i and row j. */
static float bg_point(const plenum_tracker *t, float x, float y, size_t i, size_t j)
{
	float fx = 0, fy = 0;
	if (i + 2 > t->nx)
		i = t->nx >= 2 ? t->nx - 2 : 0;
	if (j + 2 > t->ny)
		j = t->ny >= 2 ? t->ny - 2 : 0;
	if (t->nx > 1) {
		while (i + 2 < t->nx && t->tcx[i + 1] <= x)
			i++;
		fx = (x - t->tcx[i]) / (t->tcx[i + 1] - t->tcx[i]);
	}
	if (t->ny > 1) {
		while (j + 2 < t->ny && t->tcy[j + 1] <= y)
			j++;
		fy = (y - t->tcy[j]) / (t->tcy[j + 1] - t->tcy[j]);
	}
	size_t i1 = t->nx > 1 ? i + 1 : i, j1 = t->ny > 1 ? j + 1 : j;
	const float *m = t->mesh;
	float a = m[j * t->nx + i] + fy * (m[j1 * t->nx + i] - m[j * t->nx + i]);
	float b = m[j * t->nx + i1] + fy * (m[j1 * t->nx + i1] - m[j * t->nx + i1]);
	return a + fx * (b - a);
}

/* The brightest of p[0..n), in blocks of 16 that compilers turn into
 * vector instructions. */
static uint16_t span_max(const uint16_t *p, size_t n)
{
	uint16_t m[16] = {0};
	size_t i = 0;
	for (; i + 16 <= n; i += 16)
		for (int k = 0; k < 16; k++)
			m[k] = p[i + k] > m[k] ? p[i + k] : m[k];
	uint16_t best = 0;
	for (int k = 0; k < 16; k++)
		best = m[k] > best ? m[k] : best;
	for (; i < n; i++)
		best = p[i] > best ? p[i] : best;
	return best;
}

/* Finds every blob above the threshold.  Each tile is first screened with
 * a bound: the background is piecewise bilinear with breaks only at tile
 * centres, so its least value over a tile is at one of nine points; a row of
 * the tile whose brightest pixel stays under that bound plus the threshold
 * holds no blob pixel, and only the other rows are tested pixel by pixel. */
static int detect(plenum_tracker *t, const plenum_image *img, float thr)
{
	int rc;
	const size_t w = img->width;
	for (size_t j = 0; j < t->ny; j++) {
		size_t r0 = tile_edge(j, t->ny, t->rh), r1 = tile_edge(j + 1, t->ny, t->rh);
		float ys[3] = {(float)(t->ry + r0), t->tcy[j], (float)(t->ry + r1 - 1)};
		for (size_t i = 0; i < t->nx; i++) {
			size_t c0 = tile_edge(i, t->nx, t->rw), c1 = tile_edge(i + 1, t->nx, t->rw);
			float xs[3] = {(float)(t->rx + c0), t->tcx[i], (float)(t->rx + c1 - 1)};
			float lo = INFINITY;
			for (int a = 0; a < 3; a++)
				for (int b = 0; b < 3; b++) {
					float v = bg_point(t, xs[b], ys[a], i ? i - 1 : 0, j ? j - 1 : 0);
					lo = v < lo ? v : lo;
				}
			/* Rounding of the two evaluations differs by far less. */
			double bound = floor((double)lo + (double)thr - 1e-3 * (fabs((double)lo) + 1.0));
			if (bound >= 65535)
				continue;
			for (size_t r = r0; r < r1; r++) {
				const uint16_t *row = img->pixels + (t->ry + r) * w + t->rx;
				if ((double)span_max(row + c0, c1 - c0) <= bound)
					continue;
				for (size_t c = c0; c < c1; c++) {
					if ((double)row[c] <= bound || !((float)row[c] - bg_at(t, c, r) > thr))
						continue;
					uint32_t idx = (uint32_t)(r * t->rw + c);
					if (!t->label[idx] && (rc = flood(t, img, idx, thr)) < 0)
						return rc;
				}
			}
		}
	}
	return 0;
}

/* The centroid of blob `id` refined with a Gaussian window (a windowed
 * centroid in the manner of SExtractor's XWIN): the background-subtracted
 * intensities weighted by a Gaussian of half the blob's radius about the
 * current estimate, re-centred until it moves less than 1e-6 px.  The window
 * keeps far pixels' noise out; for a symmetric spot the centre is its fixed
 * point whatever the window, and half the radius still sees the rim of a
 * saturated, flat-topped spot.  Pixels of other real blobs are left out. */
static int refine(plenum_tracker *t, const plenum_image *img, uint32_t id, double *cx, double *cy)
{
	const blob *b = &t->blobs[id - 1];
	double sw_px = 0.5 * sqrt((double)b->area / PI);
	if (sw_px < 0.7)
		sw_px = 0.7;
	const double k = 1.0 / (2.0 * sw_px * sw_px);
	const ptrdiff_t half = (ptrdiff_t)ceil(4.0 * sw_px) + 1;
	const size_t span = (size_t)(2 * half + 1);
	if (span > t->wx_cap) {
		double *p = realloc(t->wx, span * sizeof *p);
		if (!p)
			return plenum_error(PLENUM_ENOMEM, "out of memory");
		t->wx = p;
		t->wx_cap = span;
	}
	double x = b->sx / b->flux, y = b->sy / b->flux;
	const ptrdiff_t xmin = (ptrdiff_t)t->rx, xmax = (ptrdiff_t)(t->rx + t->rw) - 1;
	const ptrdiff_t ymin = (ptrdiff_t)t->ry, ymax = (ptrdiff_t)(t->ry + t->rh) - 1;
	for (int iter = 0; iter < 100; iter++) {
		ptrdiff_t lx = (ptrdiff_t)floor(x) - half, hx = (ptrdiff_t)floor(x) + half;
		ptrdiff_t ly = (ptrdiff_t)floor(y) - half, hy = (ptrdiff_t)floor(y) + half;
		if (lx < xmin) lx = xmin;
		if (hx > xmax) hx = xmax;
		if (ly < ymin) ly = ymin;
		if (hy > ymax) hy = ymax;
		for (ptrdiff_t px = lx; px <= hx; px++)
			t->wx[px - lx] = exp(-k * ((double)px - x) * ((double)px - x));
		double sw = 0, swx = 0, swy = 0;
		for (ptrdiff_t py = ly; py <= hy; py++) {
			size_t r = (size_t)py - t->ry;
			double wy = exp(-k * ((double)py - y) * ((double)py - y));
			double rw = 0, rwx = 0;
			for (ptrdiff_t px = lx; px <= hx; px++) {
				size_t c = (size_t)px - t->rx;
				uint32_t l = t->label[r * t->rw + c];
				if (l && l != id && t->blobs[l - 1].area >= t->opt.min_area)
					continue;
				double e = (double)((float)img->pixels[(size_t)py * img->width + (size_t)px] - bg_at(t, c, r));
				double we = t->wx[px - lx] * e;
				rw += we;
				rwx += we * (double)px;
			}
			sw += wy * rw;
			swx += wy * rwx;
			swy += wy * rw * (double)py;
		}
		if (!(sw > 0))
			break;
		double nx = swx / sw, ny = swy / sw;
		double moved = fabs(nx - x) + fabs(ny - y);
		x = nx;
		y = ny;
		if (moved < 1e-6)
			break;
	}
	*cx = x;
	*cy = y;
	return 0;
}

int plenum_tracker_frame(plenum_track_spot *out, plenum_tracker *t, const plenum_image *img)
{
	int rc = 0;
	const plenum_track_options *o = &t->opt;
	plenum_track_spot s;
	memset(&s, 0, sizeof s);
	s.status = PLENUM_TRACK_NO_BLOB;
	s.x = s.y = NAN;
	*out = s;
	if (!img->pixels || !img->width || !img->height)
		return plenum_error(PLENUM_EINPUT, "an empty frame");
	size_t rx = 0, ry = 0, rw = img->width, rh = img->height;
	if (o->roi_w) {
		if (o->roi_x >= img->width || o->roi_y >= img->height || o->roi_w > img->width - o->roi_x ||
		    o->roi_h > img->height - o->roi_y)
			return plenum_error(PLENUM_EINPUT, "the region %zu,%zu,%zu,%zu does not fit in the %zu x %zu frame",
			                    o->roi_x, o->roi_y, o->roi_w, o->roi_h, img->width, img->height);
		rx = o->roi_x;
		ry = o->roi_y;
		rw = o->roi_w;
		rh = o->roi_h;
	}
	if ((rc = setup(t, rx, ry, rw, rh)) < 0)
		return rc;

	estimate_mesh(t, img);
	estimate_noise(t, img);
	size_t cells = t->nx * t->ny;
	memcpy(t->scratch, t->sigma, cells * sizeof *t->scratch);
	s.noise = median_float(t->scratch, cells);
	memcpy(t->scratch, t->mesh, cells * sizeof *t->scratch);
	s.background = median_float(t->scratch, cells);
	float thr = o->threshold > 0 ? (float)o->threshold : (float)(o->threshold_sigmas * s.noise);
	if (!(o->threshold > 0) && thr < 2.0f)
		thr = 2.0f; /* with less noise, a background's quantisation steps would pass for blobs */
	s.threshold = thr;

	t->nblobs = 0;
	t->ntouched = 0;
	if ((rc = detect(t, img, thr)) < 0)
		goto done;

	uint32_t best = 0, second = 0;
	for (size_t k = 0; k < t->nblobs; k++) {
		const blob *b = &t->blobs[k];
		if (b->area < o->min_area)
			continue;
		s.blobs++;
		if (!best || b->flux > t->blobs[best - 1].flux) {
			second = best;
			best = (uint32_t)k + 1;
		} else if (!second || b->flux > t->blobs[second - 1].flux) {
			second = (uint32_t)k + 1;
		}
	}
	if (!best)
		goto done;
	const blob *b = &t->blobs[best - 1];
	s.flux = b->flux;
	s.peak = b->peak;
	s.area = b->area;
	s.second_flux = second ? t->blobs[second - 1].flux : 0;
	if (second && s.second_flux >= o->reflection_ratio * s.flux) {
		s.status = PLENUM_TRACK_REFLECTION;
	} else if (b->x0 == rx || b->y0 == ry || b->x1 == rx + rw - 1 || b->y1 == ry + rh - 1) {
		s.status = PLENUM_TRACK_EDGE;
	} else {
		if ((rc = refine(t, img, best, &s.x, &s.y)) < 0)
			goto done;
		/* Noise can pull a faint blob's window anywhere; a centroid that
		 * leaves the blob falls back to the blob's own. */
		if (!(s.x >= (double)b->x0 - 0.5 && s.x <= (double)b->x1 + 0.5 &&
		      s.y >= (double)b->y0 - 0.5 && s.y <= (double)b->y1 + 0.5)) {
			s.x = b->sx / b->flux;
			s.y = b->sy / b->flux;
		}
		s.status = PLENUM_TRACK_OK;
	}

done:
	/* Leave the labels clear for the next frame. */
	for (size_t k = 0; k < t->ntouched; k++)
		t->label[t->touched[k]] = 0;
	t->ntouched = 0;
	*out = s;
	return rc;
}

/* ---- a run of frames ---- */

struct plenum_track_series {
	plenum_track_series_options opt;
	plenum_tracker *tracker;
	plenum_track_row *rows;
	size_t n, cap;
	size_t width, height; /* of the first frame */
	int finished;
	double rest_x, rest_y;
};

int plenum_track_series_new(plenum_track_series **out, const plenum_track_series_options *opt)
{
	plenum_track_series_options d = PLENUM_TRACK_SERIES_OPTIONS_INIT;
	plenum_track_series *s = NULL;
	int rc;
	*out = NULL;
	if (!opt)
		opt = &d;
	if (!(opt->interval > 0) || !isfinite(opt->interval))
		return plenum_error(PLENUM_EINPUT, "the interval between frames must be positive, not %g s", opt->interval);
	if (!(opt->skip >= 0) || !isfinite(opt->skip))
		return plenum_error(PLENUM_EINPUT, "the time skipped must be at least 0, not %g s", opt->skip);
	if (!(opt->scale >= 0) || !isfinite(opt->scale))
		return plenum_error(PLENUM_EINPUT, "the scale must be positive, not %g px/m", opt->scale);
	if (opt->rest == PLENUM_REST_GIVEN && !(isfinite(opt->rest_x) && isfinite(opt->rest_y)))
		return plenum_error(PLENUM_EINPUT, "the rest position must be finite");
	if (opt->rest == PLENUM_REST_FRAMES && opt->rest_frames < 1)
		return plenum_error(PLENUM_EINPUT, "the rest position needs at least one frame");
	if ((unsigned)opt->rest > PLENUM_REST_FRAMES || (unsigned)opt->axes > PLENUM_AXES_PLENUM ||
	    (unsigned)opt->camera > PLENUM_CAMERA_ABOVE || (unsigned)opt->top > PLENUM_DIR_MINUS_X)
		return plenum_error(PLENUM_EINPUT, "an option is outside its enumeration");
	s = calloc(1, sizeof *s);
	if (!s)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	s->opt = *opt;
	if ((rc = plenum_tracker_new(&s->tracker, &opt->frame)) < 0)
		goto done;
	*out = s;
	s = NULL;
done:
	plenum_track_series_free(s);
	return rc;
}

void plenum_track_series_free(plenum_track_series *s)
{
	if (!s)
		return;
	plenum_tracker_free(s->tracker);
	free(s->rows);
	free(s);
}

int plenum_track_series_add(plenum_track_series *s, const plenum_image *img)
{
	int rc;
	size_t frame = s->n + 1;
	if (s->finished)
		return plenum_error(PLENUM_EINPUT, "the run is already finished");
	if (s->n && (img->width != s->width || img->height != s->height))
		return plenum_error(PLENUM_EINPUT, "frame %zu is %zu x %zu pixels, but frame 1 is %zu x %zu",
		                    frame, img->width, img->height, s->width, s->height);
	if (s->n == s->cap) {
		size_t cap = s->cap ? 2 * s->cap : 256;
		plenum_track_row *p = realloc(s->rows, cap * sizeof *p);
		if (!p)
			return plenum_error(PLENUM_ENOMEM, "out of memory");
		s->rows = p;
		s->cap = cap;
	}
	plenum_track_row row;
	memset(&row, 0, sizeof row);
	row.frame = frame;
	row.t = (double)(frame - 1) * s->opt.interval;
	/* A tolerance of a millionth of a frame, so that 30 s at 0.1 s starts at
	 * frame 301 although 300 * 0.1 is not exactly 30. */
	row.written = row.t >= s->opt.skip - 1e-6 * s->opt.interval;
	row.dx = row.dy = row.r = NAN;
	row.spot.status = PLENUM_TRACK_NO_BLOB;
	row.spot.x = row.spot.y = NAN;
	int rest_frame = s->opt.rest == PLENUM_REST_FRAMES && frame <= s->opt.rest_frames;
	if (row.written || rest_frame) {
		if ((rc = plenum_tracker_frame(&row.spot, s->tracker, img)) < 0) {
			plenum_error_prefix("frame %zu", frame);
			return rc;
		}
	}
	if (!s->n) {
		s->width = img->width;
		s->height = img->height;
	}
	s->rows[s->n++] = row;
	return 0;
}

/* Offsets along plenum's axes.  A view from above maps the picture's right
 * to the top direction turned clockwise; from below the picture is mirrored,
 * so its right is the opposite. */
static void to_plenum(const plenum_track_series_options *o, double ix, double iy, double *px, double *py)
{
	double ux = 0, uy = 0;
	switch (o->top) {
	case PLENUM_DIR_PLUS_Y: uy = 1; break;
	case PLENUM_DIR_MINUS_Y: uy = -1; break;
	case PLENUM_DIR_PLUS_X: ux = 1; break;
	case PLENUM_DIR_MINUS_X: ux = -1; break;
	}
	double rxv = uy, ryv = -ux; /* clockwise from up, seen from above */
	if (o->camera == PLENUM_CAMERA_BELOW) {
		rxv = -rxv;
		ryv = -ryv;
	}
	double vx = ix, vy = -iy; /* the picture with y up */
	*px = vx * rxv + vy * ux;
	*py = vx * ryv + vy * uy;
}

int plenum_track_series_finish(plenum_track_series *s)
{
	double sx = 0, sy = 0;
	size_t k = 0;
	if (s->opt.rest == PLENUM_REST_GIVEN) {
		s->rest_x = s->opt.rest_x;
		s->rest_y = s->opt.rest_y;
	} else {
		size_t upto = s->n;
		if (s->opt.rest == PLENUM_REST_FRAMES) {
			if (s->n < s->opt.rest_frames)
				return plenum_error(PLENUM_EINPUT, "the run has %zu frames, fewer than the %zu "
				                    "asked for the rest position", s->n, s->opt.rest_frames);
			upto = s->opt.rest_frames;
		}
		for (size_t i = 0; i < upto; i++) {
			const plenum_track_row *r = &s->rows[i];
			if (r->spot.status != PLENUM_TRACK_OK || (s->opt.rest == PLENUM_REST_MEAN && !r->written))
				continue;
			sx += r->spot.x;
			sy += r->spot.y;
			k++;
		}
		if (!k && s->opt.rest == PLENUM_REST_FRAMES)
			return plenum_error(PLENUM_EINPUT, "the tip is missing from all of the first %zu frames, "
			                    "so they give no rest position; give the rest position instead",
			                    s->opt.rest_frames);
		s->rest_x = k ? sx / (double)k : NAN;
		s->rest_y = k ? sy / (double)k : NAN;
	}
	for (size_t i = 0; i < s->n; i++) {
		plenum_track_row *r = &s->rows[i];
		if (r->spot.status != PLENUM_TRACK_OK)
			continue;
		double ix = r->spot.x - s->rest_x, iy = r->spot.y - s->rest_y;
		if (s->opt.axes == PLENUM_AXES_PLENUM)
			to_plenum(&s->opt, ix, iy, &r->dx, &r->dy);
		else {
			r->dx = ix;
			r->dy = iy;
		}
		r->r = sqrt(ix * ix + iy * iy);
	}
	s->finished = 1;
	return 0;
}

const plenum_track_row *plenum_track_series_rows(const plenum_track_series *s, size_t *n)
{
	*n = s->n;
	return s->rows;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

void plenum_track_series_summary(plenum_track_summary *out, const plenum_track_series *s)
{
	memset(out, 0, sizeof *out);
	out->frames = s->n;
	out->rest_x = s->rest_x;
	out->rest_y = s->rest_y;
	out->mean_r = out->max_r = out->threshold = out->noise = NAN;
	double sum = 0;
	size_t ok = 0, tracked = 0;
	for (size_t i = 0; i < s->n; i++) {
		const plenum_track_row *r = &s->rows[i];
		if (!r->written) {
			out->skipped++;
			continue;
		}
		out->written++;
		if (r->spot.status != PLENUM_TRACK_OK) {
			out->missing++;
			out->missing_by[r->spot.status]++;
			continue;
		}
		ok++;
		sum += r->r;
		if (ok == 1 || r->r > out->max_r)
			out->max_r = r->r;
	}
	if (ok)
		out->mean_r = sum / (double)ok;
	double *v = malloc((s->n ? s->n : 1) * sizeof *v);
	double *u = malloc((s->n ? s->n : 1) * sizeof *u);
	if (v && u) {
		int rest_frames = s->opt.rest == PLENUM_REST_FRAMES;
		for (size_t i = 0; i < s->n; i++)
			if (s->rows[i].written || (rest_frames && s->rows[i].frame <= s->opt.rest_frames)) {
				v[tracked] = s->rows[i].spot.threshold;
				u[tracked++] = s->rows[i].spot.noise;
			}
		if (tracked) {
			qsort(v, tracked, sizeof *v, cmp_double);
			qsort(u, tracked, sizeof *u, cmp_double);
			out->threshold = v[tracked / 2];
			out->noise = u[tracked / 2];
		}
	}
	free(v);
	free(u);
}

/* v, or 0 when it would print as "-0.000". */
static double unsigned_zero(double v, double half_ulp)
{
	return fabs(v) < half_ulp ? 0.0 : v;
}

int plenum_track_series_write(plenum_buf *out, const plenum_track_series *s, char sep)
{
	int rc;
	int mm = s->opt.scale > 0;
	if (!s->finished)
		return plenum_error(PLENUM_EINPUT, "the run is not finished");
	if ((rc = plenum_buf_printf(out, "frame%ct%cx_px%cy_px%cr_px", sep, sep, sep, sep)) < 0)
		return rc;
	if (mm && (rc = plenum_buf_printf(out, "%cx_mm%cy_mm%cr_mm", sep, sep, sep)) < 0)
		return rc;
	if ((rc = plenum_buf_printf(out, "%cstatus\n", sep)) < 0)
		return rc;
	double to_mm = mm ? 1000.0 / s->opt.scale : 0;
	for (size_t i = 0; i < s->n; i++) {
		const plenum_track_row *r = &s->rows[i];
		if (!r->written)
			continue;
		if ((rc = plenum_buf_printf(out, "%zu%c%.9g%c", r->frame, sep, r->t, sep)) < 0)
			return rc;
		if (r->spot.status == PLENUM_TRACK_OK) {
			rc = plenum_buf_printf(out, "%.3f%c%.3f%c%.3f", unsigned_zero(r->dx, 5e-4), sep,
			                       unsigned_zero(r->dy, 5e-4), sep, r->r);
			if (rc >= 0 && mm)
				rc = plenum_buf_printf(out, "%c%.4f%c%.4f%c%.4f", sep, unsigned_zero(r->dx * to_mm, 5e-5),
				                       sep, unsigned_zero(r->dy * to_mm, 5e-5), sep, r->r * to_mm);
		} else {
			rc = plenum_buf_printf(out, "%c%c", sep, sep);
			if (rc >= 0 && mm)
				rc = plenum_buf_printf(out, "%c%c%c", sep, sep, sep);
		}
		if (rc < 0 || (rc = plenum_buf_printf(out, "%c%s\n", sep,
		                                      plenum_track_status_to_string(r->spot.status))) < 0)
			return rc;
	}
	return 0;
}
