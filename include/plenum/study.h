/* plenum/study.h: a design-space study, the paper's closing question ("the
 * affect of the aperture number, sizes, and positions on the pendulum
 * motion") asked over a grid of cells.  A study spec (XML, namespace
 * urn:plenum:study:1, schema designs/plenum-study.xsd) names a base design,
 * axes (hole count, spacing, drills, array size, pendulum length, cone
 * radius, supply) and, per cell, how many random layouts to score and how
 * many optimisations of what budget to run.  Every cell's seeds derive from
 * the study seed and the cell's coordinates, so a cell can be recomputed
 * alone and gives the same bytes.
 *
 *     plenum_study *s = NULL;
 *     if (plenum_study_load(&s, "study.xml", NULL) < 0) ...
 *     plenum_study_run_options ro = PLENUM_STUDY_RUN_OPTIONS_INIT;
 *     if (plenum_study_run(s, "out", &ro) < 0) ...   (resumes: finished cells are kept)
 *     plenum_study_free(s);
 *
 * The work of a cell is split into tasks (one per random layout, one per
 * optimisation), each a pure function of the spec and the task's
 * coordinates; plenum_study_run hands them to its own thread and to the
 * workers of a transport (MPI ranks, study_mpi.c), collects the results as
 * bytes, and writes DIR alone.  The library never prints: progress comes
 * through a callback. */
#ifndef PLENUM_STUDY_H
#define PLENUM_STUDY_H

#include <stddef.h>
#include <stdint.h>
#include "common.h"
#include "design.h"
#include "evaluate.h"
#include "optimise.h"

#ifdef __cplusplus
extern "C" {
#endif

#define PLENUM_STUDY_NS "urn:plenum:study:1"
#define PLENUM_STUDY_CELLS_MAX 100000    /* cells in one study */
#define PLENUM_STUDY_VALUES_MAX 256      /* values on one axis */
#define PLENUM_STUDY_HOLES_MAX 10000     /* holes of one cell */

/* The axes a study may vary, in the order of a cell's coordinates. */
typedef enum {
	PLENUM_AXIS_HOLES,           /* hole count */
	PLENUM_AXIS_MIN_SPACING,     /* m, centre to centre */
	PLENUM_AXIS_DRILLS,          /* an allowed drill range, #40-#25 (#32: one drill) */
	PLENUM_AXIS_ARRAY_SIZE,      /* m: a rectangle's side (square), a disc's radius */
	PLENUM_AXIS_PENDULUM_LENGTH, /* m */
	PLENUM_AXIS_CONE_RADIUS,     /* m */
	PLENUM_AXIS_SUPPLY           /* Pa absolute (a pressure supply) or m^3/s (a flow) */
} plenum_study_axis;
#define PLENUM_STUDY_AXES 7
/* "holes", "min-spacing", "drills", "array-size", "pendulum-length",
 * "cone-radius", "supply": the spec's element names. */
const char *plenum_study_axis_to_string(plenum_study_axis a);
int plenum_study_axis_from_string(plenum_study_axis *out, const char *s);

typedef struct plenum_study plenum_study;

typedef struct {
	/* The base design to use instead of the one the spec names (MPI
	 * workers get it from rank 0 rather than from a file); NULL: read
	 * the spec's, relative to the spec's folder. */
	const plenum_design *base;
} plenum_study_load_options;
#define PLENUM_STUDY_LOAD_OPTIONS_INIT {.base = NULL}

/* Reads and checks a spec (hostile input: no DTDs, no entities, nothing
 * outside the file but the base design it names, bounded sizes).  *out
 * belongs to the caller (plenum_study_free).  Errors name the file, the
 * line and the element. */
int plenum_study_load(plenum_study **out, const char *path, const plenum_study_load_options *opts);
/* The same from memory; dir is the folder a relative base path starts
 * from, name is used in messages. */
int plenum_study_parse(plenum_study **out, const char *data, size_t len, const char *name,
                       const char *dir, const plenum_study_load_options *opts);
void plenum_study_free(plenum_study *s);

/* The spec's bytes and the base design's XML, for a worker to rebuild the
 * same study with plenum_study_parse and .base. */
const char *plenum_study_spec_bytes(const plenum_study *s, size_t *len);
const plenum_design *plenum_study_base(const plenum_study *s);

size_t plenum_study_cell_count(const plenum_study *s);
/* Tasks of every cell: the random layouts, then the optimisations. */
unsigned plenum_study_task_count(const plenum_study *s);
/* The cell's name ("holes-24_drills-40-25"), unique in the study and the
 * stem of its files; written into buf of size n. */
const char *plenum_study_cell_name(const plenum_study *s, size_t cell, char *buf, size_t n);
/* The index of the cell named name, or -1. */
long plenum_study_cell_find(const plenum_study *s, const char *name);
/* The cell's design: the base with the cell's coordinates applied and no
 * holes.  out is initialised here; the caller frees it. */
int plenum_study_cell_design(plenum_design *out, const plenum_study *s, size_t cell);
/* The hole count of the cell. */
size_t plenum_study_cell_holes(const plenum_study *s, size_t cell);
/* The cell's seed: splitmix64 over the study seed and the cell's values
 * (not their positions on the axes, so another study with the same seed
 * and the same values gives the same cell). */
uint64_t plenum_study_cell_seed(const plenum_study *s, size_t cell);
/* The seed of task t of the cell. */
uint64_t plenum_study_task_seed(const plenum_study *s, size_t cell, unsigned task);
/* Evaluations a task costs at most (1 for a random layout; the budget and
 * the re-scores for an optimisation), for progress estimates. */
long plenum_study_task_cost(const plenum_study *s, unsigned task);
/* A hash of everything a cell's results depend on, which a finished
 * cell's file records; a rerun keeps a cell only when it matches. */
uint64_t plenum_study_cell_fingerprint(const plenum_study *s, size_t cell);

/* ---- tasks ---- */

typedef struct {
	unsigned threads;            /* per evaluation; 0: the online cores */
	/* Polled during a task; when it becomes nonzero the task stops and
	 * returns PLENUM_ESTOPPED.  May be NULL. */
	const volatile int *stop;
	/* Incremented (relaxed) after every evaluation, for progress.  May be NULL. */
	long *evaluations;
} plenum_study_task_options;
#define PLENUM_STUDY_TASK_OPTIONS_INIT {.threads = 0, .stop = NULL, .evaluations = NULL}

/* Computes task t of cell c and appends its result (a self-delimiting
 * record: one TSV row and, for an optimisation, the best design's XML) to
 * out.  The bytes depend on nothing but the spec and (c, t). */
int plenum_study_task_run(plenum_buf *out, const plenum_study *s, size_t cell, unsigned task,
                          const plenum_study_task_options *opts);

/* ---- running a study ---- */

/* Where the tasks go besides the runner's own thread: workers 1..workers
 * (MPI ranks).  send hands task (cell, task) to an idle worker; poll
 * returns 1 and fills *worker and result (appending) when a result has
 * arrived, 0 when none has; close tells every worker that the study is
 * over.  Negative returns are errors with the message set. */
typedef struct {
	int workers;
	int (*send)(void *ctx, int worker, size_t cell, unsigned task);
	int (*poll)(void *ctx, int *worker, plenum_buf *result);
	int (*close)(void *ctx);
	void *ctx;
} plenum_study_transport;

typedef struct {
	size_t cells_total;      /* cells of the study (or of the selection) */
	size_t cells_done;       /* finished, kept ones included */
	size_t cells_kept;       /* finished by an earlier run */
	long evaluations;        /* evaluations by this run so far */
	long evaluations_left;   /* an upper bound on those still to come */
	double elapsed;          /* s since this run began */
} plenum_study_progress;
/* Called now and then (after every cell written, and once at the end);
 * nonzero stops the study. */
typedef int (*plenum_study_progress_fn)(const plenum_study_progress *p, void *payload);

typedef struct {
	unsigned threads;               /* per evaluation of the runner's thread; 0: cores */
	const plenum_study_transport *transport; /* NULL: this process alone */
	const char *only;               /* compute only the cell of this name; NULL: all */
	/* Set asynchronously (a signal handler) to stop: the tasks under way are
	 * dropped, finished cells stay, and the run returns PLENUM_ESTOPPED. */
	const volatile int *stop;
	plenum_study_progress_fn progress;
	void *payload;
} plenum_study_run_options;
#define PLENUM_STUDY_RUN_OPTIONS_INIT                                                  \
	{.threads = 0, .transport = NULL, .only = NULL, .stop = NULL, .progress = NULL, \
	 .payload = NULL}

/* Runs every unfinished cell into dir (created if missing): dir/cells/NAME.tsv
 * and NAME.xml per cell, then, once every cell is finished, dir/summary.tsv
 * and dir/study.pdf.  Each file is written atomically; a cell whose file
 * exists with a matching fingerprint is kept byte for byte, one with another
 * fingerprint is refused (PLENUM_EINPUT: another study's folder).  Returns
 * 0, PLENUM_ESTOPPED when stopped, or a negative status. */
int plenum_study_run(const plenum_study *s, const char *dir, const plenum_study_run_options *opts);

/* Writes summary.tsv and study.pdf from the cells' files in dir (all must
 * be finished). */
int plenum_study_write_summary(const plenum_study *s, const char *dir);

#ifdef __cplusplus
}
#endif
#endif
