/* plenum/track.h: the pendulum tip from video frames, as the paper's
 * "Machine Vision Data Collection" does it: grayscale PGM frames (P5 and P2,
 * 8 and 16 bit) in, the LED's sub-pixel position per frame out.
 *
 * Image coordinates: x counts columns to the right, y counts rows downward,
 * as a picture is displayed; (0, 0) is the centre of the top-left pixel.
 * Offsets from the rest position come out along these image axes, or along
 * plenum's axes (+x right, +y away from the operator, seen from above the
 * drilled side) with PLENUM_AXES_PLENUM.  A camera below the sheet looking up
 * sees the mirror image of the sheet seen from above; since image rows also
 * count downward, the two reversals combine into a rotation: with the
 * picture's top edge toward +y, plenum x = -image x and plenum y = -image y.
 *
 *     plenum_track_series_options o = PLENUM_TRACK_SERIES_OPTIONS_INIT;
 *     plenum_track_series *s = NULL;
 *     plenum_image img = PLENUM_IMAGE_INIT;
 *     plenum_buf buf = PLENUM_BUF_INIT;
 *     plenum_pgm_limits lim = PLENUM_PGM_LIMITS_INIT;
 *     plenum_track_series_new(&s, &o);
 *     while (plenum_pgm_read(&img, stdin, &lim) == 0)
 *             plenum_track_series_add(s, &img);   (check the status)
 *     plenum_track_series_finish(s);
 *     plenum_track_series_write(&buf, s, ',');
 *     plenum_track_series_free(s);
 *     plenum_image_free(&img);
 *     plenum_buf_free(&buf);
 */
#ifndef PLENUM_TRACK_H
#define PLENUM_TRACK_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "common.h"
#include "pgm.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- one frame: the brightest blob and its centroid ---- */

typedef enum {
	PLENUM_TRACK_OK,         /* "ok" */
	PLENUM_TRACK_NO_BLOB,    /* "missing:no-blob": nothing above the threshold */
	PLENUM_TRACK_REFLECTION, /* "missing:reflection": two comparable blobs */
	PLENUM_TRACK_EDGE        /* "missing:edge": the blob touches the border */
} plenum_track_status;
/* "ok", "missing:no-blob", "missing:reflection", "missing:edge". */
const char *plenum_track_status_to_string(plenum_track_status s);
int plenum_track_status_from_string(plenum_track_status *out, const char *s);

typedef struct {
	double threshold;        /* levels above the background; 0 = auto (default) */
	double threshold_sigmas; /* auto threshold in background noise sigmas, 5 */
	double reflection_ratio; /* a second blob with at least this fraction of the
	                            brightest blob's flux makes the frame ambiguous, 0.5 */
	size_t min_area;         /* pixels; smaller blobs are noise, 3 */
	size_t tile;             /* pixels, side of a background tile, 32 */
	size_t roi_x, roi_y;     /* pixels, top-left corner of the region searched, 0 */
	size_t roi_w, roi_h;     /* pixels; 0 = the whole frame (default) */
} plenum_track_options;
#define PLENUM_TRACK_OPTIONS_INIT                                                      \
	{.threshold = 0, .threshold_sigmas = 5, .reflection_ratio = 0.5, .min_area = 3,   \
	 .tile = 32, .roi_x = 0, .roi_y = 0, .roi_w = 0, .roi_h = 0}

/* What one frame gave.  Positions are image coordinates. */
typedef struct {
	plenum_track_status status;
	double x, y;        /* px, intensity-weighted centroid (NaN when missing) */
	double flux;        /* levels * px above the background, brightest blob */
	double second_flux; /* the same for the next brightest blob, 0 if none */
	double peak;        /* levels above the background at the brightest pixel */
	size_t area;        /* px above the threshold */
	size_t blobs;       /* blobs of at least min_area */
	double background;  /* levels, median of the background tiles */
	double noise;       /* levels, robust standard deviation of the background */
	double threshold;   /* levels above the background, as used */
} plenum_track_spot;

/* The per-frame engine; it keeps its buffers between frames. */
typedef struct plenum_tracker plenum_tracker;
int plenum_tracker_new(plenum_tracker **out, const plenum_track_options *opt);
void plenum_tracker_free(plenum_tracker *t);
/* Finds the tip in one frame.  The background is estimated from the frame
 * alone: the median of each tile of the region (sampled every other pixel),
 * interpolated bilinearly between tile centres (after SExtractor's background
 * mesh, Bertin and Arnouts 1996); the noise from the lower half of each
 * tile's samples, which the bright spot cannot reach.  Pixels above
 * background + threshold form 8-connected blobs; the brightest by flux is
 * the tip, and its centroid is refined over a disc of twice the blob's radius
 * with the background-subtracted intensities as weights, re-centred until it
 * settles.  Fails when the region does not fit in the frame (or memory
 * runs out); a frame without the tip is an outcome, not a failure. */
int plenum_tracker_frame(plenum_track_spot *out, plenum_tracker *t, const plenum_image *img);

/* ---- a run of frames ---- */

typedef enum {
	PLENUM_REST_MEAN,   /* the mean of every tracked position (default) */
	PLENUM_REST_GIVEN,  /* rest_x, rest_y */
	PLENUM_REST_FRAMES  /* the mean position over the first rest_frames frames */
} plenum_rest_mode;

typedef enum { PLENUM_AXES_IMAGE, PLENUM_AXES_PLENUM } plenum_track_axes;
const char *plenum_track_axes_to_string(plenum_track_axes a);     /* "image", "plenum" */
int plenum_track_axes_from_string(plenum_track_axes *out, const char *s);

typedef enum { PLENUM_CAMERA_BELOW, PLENUM_CAMERA_ABOVE } plenum_camera_view;
const char *plenum_camera_view_to_string(plenum_camera_view v);   /* "below", "above" */
int plenum_camera_view_from_string(plenum_camera_view *out, const char *s);

/* A direction of plenum's frame. */
typedef enum { PLENUM_DIR_PLUS_Y, PLENUM_DIR_MINUS_Y, PLENUM_DIR_PLUS_X, PLENUM_DIR_MINUS_X } plenum_direction;
const char *plenum_direction_to_string(plenum_direction d);       /* "+y", "-y", "+x", "-x" */
int plenum_direction_from_string(plenum_direction *out, const char *s);

typedef struct {
	plenum_track_options frame;
	double interval;        /* s, time between frames, 0.5 */
	double skip;            /* s, frames before this time are not written, 0 */
	plenum_rest_mode rest;  /* PLENUM_REST_MEAN */
	double rest_x, rest_y;  /* px, image coordinates, PLENUM_REST_GIVEN only */
	size_t rest_frames;     /* frames, PLENUM_REST_FRAMES only */
	double scale;           /* px per m; 0 = no length columns (default) */
	plenum_track_axes axes; /* PLENUM_AXES_IMAGE */
	plenum_camera_view camera; /* PLENUM_CAMERA_BELOW, with PLENUM_AXES_PLENUM */
	plenum_direction top;   /* where the picture's top edge points, PLENUM_DIR_PLUS_Y */
} plenum_track_series_options;
#define PLENUM_TRACK_SERIES_OPTIONS_INIT                                                \
	{.frame = PLENUM_TRACK_OPTIONS_INIT, .interval = 0.5, .skip = 0,                   \
	 .rest = PLENUM_REST_MEAN, .rest_x = 0, .rest_y = 0, .rest_frames = 0, .scale = 0, \
	 .axes = PLENUM_AXES_IMAGE, .camera = PLENUM_CAMERA_BELOW, .top = PLENUM_DIR_PLUS_Y}

/* One frame of a run. */
typedef struct {
	size_t frame;           /* 1 for the first frame read */
	double t;               /* s, (frame - 1) * interval */
	int written;            /* 0 for frames before skip */
	plenum_track_spot spot;
	double dx, dy;          /* px from the rest position along the output axes */
	double r;               /* px from the rest position */
} plenum_track_row;

typedef struct {
	size_t frames;          /* frames read */
	size_t skipped;         /* frames before skip (not written) */
	size_t written;         /* rows written */
	size_t missing;         /* written rows without a position */
	size_t missing_by[4];   /* the same by plenum_track_status */
	double rest_x, rest_y;  /* px, image coordinates */
	double mean_r, max_r;   /* px, over the written positions (NaN if none) */
	double threshold;       /* levels, median over tracked frames */
	double noise;           /* levels, median over tracked frames */
} plenum_track_summary;

typedef struct plenum_track_series plenum_track_series;
/* Checks the options (a positive interval, a non-negative skip, finite
 * values, rest_frames > 0 with PLENUM_REST_FRAMES). */
int plenum_track_series_new(plenum_track_series **out, const plenum_track_series_options *opt);
void plenum_track_series_free(plenum_track_series *s);
/* Tracks the next frame.  Refuses a frame whose size differs from the first
 * one's or that the region does not fit, the message naming the frame.
 * Frames before skip that do not count toward the rest are only counted. */
int plenum_track_series_add(plenum_track_series *s, const plenum_image *img);
/* Fixes the rest position and the offsets; fails when the rest comes from
 * frames in which the tip was never found. */
int plenum_track_series_finish(plenum_track_series *s);
const plenum_track_row *plenum_track_series_rows(const plenum_track_series *s, size_t *n);
void plenum_track_series_summary(plenum_track_summary *out, const plenum_track_series *s);
/* Appends the table, after plenum_track_series_finish: a header line
 * frame,t,x_px,y_px,r_px[,x_mm,y_mm,r_mm],status (with sep between fields),
 * then one line per written frame; a missing frame leaves its position
 * fields empty. */
int plenum_track_series_write(plenum_buf *out, const plenum_track_series *s, char sep);

#ifdef __cplusplus
}
#endif
#endif
