/* src/study/study_internal.h: the study's parts shared by its files (spec,
 * tasks, cell files, plots, the runner); private to the library. */
#ifndef PLENUM_STUDY_INTERNAL_H
#define PLENUM_STUDY_INTERNAL_H

#include "plenum/study.h"

#define PLENUM_STUDY_NAME_MAX_ 512 /* bytes of a cell's name */

typedef struct {
	char text[48]; /* as written in the spec */
	double v;      /* SI value (holes: the count) */
	int small, large; /* drills only */
	int flow;      /* supply only: 1 a flow, 0 a pressure */
} plenum_study_value_;

typedef struct {
	int present;
	size_t n;
	plenum_study_value_ values[PLENUM_STUDY_VALUES_MAX];
} plenum_study_axis_;

struct plenum_study {
	char name[128];
	uint64_t seed;
	char *spec;
	size_t spec_len;
	plenum_design base;
	plenum_study_axis_ axes[PLENUM_STUDY_AXES];
	size_t cells;
	unsigned random;           /* random layouts per cell */
	unsigned seeds;            /* optimisations per cell */
	long evaluations;          /* budget of each optimisation */
	plenum_opt_algorithm algorithm;
	plenum_eval_options eval;  /* releases, duration, dt, seed; threads unset */
	int heat_x, heat_y;        /* axes of the heat map, -1: the first two varied */
};

uint64_t plenum_study_mix_(uint64_t x);
void plenum_study_cell_coords_(const plenum_study *s, size_t cell, size_t idx[PLENUM_STUDY_AXES]);

/* One task's result as the cell file keeps it. */
typedef struct {
	int optimised;      /* 0: a random layout */
	unsigned index;     /* among the cell's random layouts or optimisations */
	uint64_t seed;
	int ok;             /* 0: the layout could not be placed (j NaN) */
	double j, coverage, lyapunov, chaotic_fraction, free_swing, valve_dp;
	double j_in_sample; /* optimisations: the best J on the search's set */
	long evaluations;
} plenum_study_row_;

/* A result record: "R cell task evaluations rowlen xmllen\n", the row,
 * then the design's XML (optimisations only). */
int plenum_study_record_parse_(const char *data, size_t len, size_t *cell, unsigned *task,
                               const char **row, size_t *rowlen, const char **xml,
                               size_t *xmllen, size_t *used);
int plenum_study_row_parse_(plenum_study_row_ *out, const char *line, size_t len);
/* The random layout of task t of a cell (what the task scored). */
int plenum_study_random_design_(plenum_design *out, const plenum_study *s, size_t cell,
                                unsigned task, int *placed_all);

/* Creates dir and dir/cells when missing. */
int plenum_study_make_dirs_(const char *dir);
/* Removes the temporary files that a killed run left in dir. */
void plenum_study_clean_stale_(const char *dir);
/* The cell files' paths under dir. */
void plenum_study_cell_path_(char *buf, size_t n, const plenum_study *s, const char *dir,
                             size_t cell, const char *ext);
/* 1 when the cell's file exists with this study's fingerprint, 0 when it
 * does not exist, PLENUM_EINPUT when it belongs to other parameters. */
int plenum_study_cell_done_(const plenum_study *s, const char *dir, size_t cell);
/* Writes a finished cell's files from its tasks' records (in task order). */
int plenum_study_cell_write_(const plenum_study *s, const char *dir, size_t cell,
                             plenum_buf *const *records);

/* The cells' summaries, read back from their files. */
typedef struct {
	size_t nr, no;           /* random layouts and optimisations placed */
	double rq[5], oq[5];     /* quantiles 0, 0.25, 0.5, 0.75, 1 (NaN: none) */
	int best_optimised;
	double best_j, valve_dp;
	long evaluations;
	double *jr, *jo;         /* the J values, sorted (nr and no of them); owned */
} plenum_study_cell_summary_;
void plenum_study_cell_summary_free_(plenum_study_cell_summary_ *cs);
int plenum_study_cell_read_(plenum_study_cell_summary_ *out, const plenum_study *s,
                            const char *dir, size_t cell);
/* The PDF of the study's plots. */
int plenum_study_plot_(const plenum_study *s, const plenum_study_cell_summary_ *cs,
                       const char *path);
double plenum_study_quantile_(const double *sorted, size_t n, double p);

#endif
