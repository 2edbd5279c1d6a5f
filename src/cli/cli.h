/* src/cli/cli.h: what the commands share: messages, exit statuses, option
 * parsing of quantities, loading designs.  Only the CLI prints. */
#ifndef PLENUM_CLI_H
#define PLENUM_CLI_H

#include <stdint.h>
#include "plenum.h"

/* Exit statuses of the command-line contract. */
enum { CLI_OK = 0, CLI_FAIL = 1, CLI_USAGE = 2 };

typedef struct {
	const char *name;
	int (*run)(int argc, char **argv); /* argv[0] is the command name */
	const char *summary;
} cli_command;

/* "plenum: message" on stderr. */
void cli_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
void cli_warn(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* "plenum: " + the library's last error. */
void cli_lib_error(void);
/* Prints "plenum CMD: message" and a hint to --help; returns CLI_USAGE. */
int cli_usage(const char *cmd, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* A warning callback for plenum_load_options. */
void cli_warn_cb(const char *message, void *payload);
/* Flushes and closes standard output, checking both; on failure prints
 * why and returns CLI_FAIL.  main() calls it after every command, so no
 * command can end 0 with its output lost. */
int cli_finish_stdout(void);
/* Flushes standard output now; on failure prints why and returns CLI_FAIL.
 * For commands that print as they go, so that they stop at the first
 * failure with its reason. */
int cli_flush_stdout(void);
/* Is stderr a terminal (for live progress lines)? */
int cli_stderr_is_tty(void);

/* Option values; each returns 0 or prints a usage error and returns CLI_USAGE. */
int cli_qty(const char *cmd, const char *opt, const char *text, plenum_quantity q, double *out);
int cli_qty_pair(const char *cmd, const char *opt, const char *text, plenum_quantity q,
                 double *a, double *b);
int cli_uint(const char *cmd, const char *opt, const char *text, unsigned long long max,
             unsigned long long *out);
int cli_seed(const char *cmd, const char *text, uint64_t *out);
/* A valve setting above ambient (Pa, kPa, mmH2O, inH2O), 0 to 10 MPa. */
int cli_pressure(const char *cmd, const char *text, double *out);
/* "LABEL yes: ..." or "LABEL no ..." for the design's calibration. */
void cli_print_calibration(FILE *f, const char *label, const plenum_design *d);
int cli_number(const char *cmd, const char *opt, const char *text, double *out);

/* --drills LIST and --max-drills K of random and optimise: the drills a
 * maker owns and how many distinct ones a layout may use. */
typedef struct {
	int has_drills;
	plenum_drill_set drills;
	int max_drills; /* 0: not given */
} cli_drill_choice;
#define CLI_DRILL_CHOICE_INIT {.has_drills = 0, .drills = {.count = 0}, .max_drills = 0}
/* Prints the help lines of --drills and --max-drills, their text starting
 * at column col as the command's other options do. */
void cli_drills_help(int col);
/* Parses --drills (is_max 0) or --max-drills (1) into c.  Returns CLI_OK,
 * CLI_FAIL for an unknown drill or a count of 0 (the message printed), or
 * CLI_USAGE for a count that is no number. */
int cli_drill_option(const char *cmd, int is_max, const char *text, cli_drill_choice *c);
/* Puts the choice into d (before d is validated). */
void cli_apply_drills(const cli_drill_choice *c, plenum_design *d);

/* --svg-origin, taken from the arguments of any command by main(). */
extern int cli_has_svg_origin;
extern double cli_svg_origin_x, cli_svg_origin_y; /* m */

/* Loads a design, printing warnings and errors; returns CLI_OK or CLI_FAIL.
 * d must be freed by the caller either way.  opts may be NULL.  Applies
 * --svg-origin. */
int cli_load_design(const char *path, plenum_design *d, const plenum_load_options *opts);

/* The command table (main.c). */
extern const cli_command cli_commands[];

#define CLI_DEFAULT_DESIGN "designs/default.xml"

#endif
