/* src/cli/cli.h: what the commands share: messages, exit statuses, option
 * tables, option parsing of quantities, loading designs.  Only the CLI
 * prints. */
#ifndef PLENUM_CLI_H
#define PLENUM_CLI_H

#include <getopt.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include "plenum.h"

/* Exit statuses of the command-line contract. */
enum { CLI_OK = 0, CLI_FAIL = 1, CLI_USAGE = 2 };

typedef struct {
	const char *name;
	int (*run)(int argc, char **argv); /* argv[0] is the command name */
	const char *summary;
} cli_command;

/* One option of a command, in the manner of libgit2's cli_opt_spec: each
 * command declares one table of them, ended by {0}, from which both
 * getopt_long's arguments (cli_getopt_init) and the options of its --help
 * (cli_opt_help) are made.  Options several commands take are the shared
 * entries CLI_OPT_* below. */
typedef struct {
	const char *name;  /* --name; NULL for a positional argument, listed in --help only */
	char short_name;   /* -x as well, or 0; its key must be the same letter */
	const char *arg;   /* its value in --help ("FILE"), and it takes one; NULL for a flag */
	int key;           /* what getopt_long returns for it */
	const char *help;  /* one paragraph, wrapped by cli_opt_help; NULL: accepted, not listed */
} cli_opt;

/* The keys of the shared entries, clear of the letters and the 256 up that
 * commands give their own options. */
enum {
	CLI_KEY_SVG_ORIGIN = 1024, CLI_KEY_FAILED, CLI_KEY_FORMAT, CLI_KEY_SEED, CLI_KEY_THREADS,
	CLI_KEY_RELEASES,
	CLI_KEY_DURATION, CLI_KEY_DT, CLI_KEY_MODEL, CLI_KEY_PRESSURE, CLI_KEY_QUIET, CLI_KEY_DRILLS,
	CLI_KEY_MAX_DRILLS
};

/* Entries that mean the same in every command that takes them. */
#define CLI_OPT_HELP {"help", 'h', NULL, 'h', "show this help"}
#define CLI_OPT_QUIET {"quiet", 0, NULL, CLI_KEY_QUIET, "no progress line"}
/* --svg-origin, parsed by cli_svg_origin into the command's load options. */
#define CLI_OPT_SVG_ORIGIN                                                                  \
	{"svg-origin", 0, "X,Y", CLI_KEY_SVG_ORIGIN,                                        \
	 "for any command that reads an .svg layout: the page point (e.g. 114.3mm,114.3mm "  \
	 "from the page's top left) that is the sheet centre; default: the centre of a "      \
	 "rectangle with id or label \"sheet\", else of the page"}
/* --drills and --max-drills, parsed by cli_drill_option. */
#define CLI_OPT_DRILLS                                                                      \
	{"drills", 0, "LIST", CLI_KEY_DRILLS,                                                 \
	 "the drills you own, which holes may take: number drills and metric drills in "      \
	 "0.1 mm steps, listed or as ranges, e.g. #40,#35,#30,#25 or #40-#25 or 2.0mm-3.5mm " \
	 "(default: the design's list)"},                                                     \
	{"max-drills", 0, "K", CLI_KEY_MAX_DRILLS,                                            \
	 "at most K distinct drills in the layout, each a tool change (default: the "         \
	 "design's, else no limit)"}
#define CLI_OPT_MODEL                                                                       \
	{"model", 0, "NAME", CLI_KEY_MODEL, "physical (default) or paper (the paper's program)"}
/* Entries whose name, value and key are shared but whose text says what
 * they mean to the command. */
#define CLI_OPT_OUTPUT(arg, help) {"output", 'o', arg, 'o', help}
#define CLI_OPT_FORMAT(arg, help) {"format", 0, arg, CLI_KEY_FORMAT, help}
#define CLI_OPT_SEED(help) {"seed", 0, "N", CLI_KEY_SEED, help}
#define CLI_OPT_THREADS(help) {"threads", 0, "N", CLI_KEY_THREADS, help}
#define CLI_OPT_RELEASES(help) {"releases", 0, "K", CLI_KEY_RELEASES, help}
#define CLI_OPT_DURATION(help) {"duration", 0, "DUR", CLI_KEY_DURATION, help}
#define CLI_OPT_DT(help) {"dt", 0, "DUR", CLI_KEY_DT, help}
#define CLI_OPT_PRESSURE(help) {"pressure", 0, "P", CLI_KEY_PRESSURE, help}

/* getopt_long's arguments for a table (':' first, so that a missing value
 * comes back as ':'), and where --svg-origin goes: cli_getopt_next takes it
 * itself, into the command's load options. */
#define CLI_OPTS_MAX 40
typedef struct {
	struct option longopts[CLI_OPTS_MAX + 1];
	char shortopts[2 * CLI_OPTS_MAX + 2];
	const char *cmd;
	plenum_load_options *lo;
	plenum_load_options unused; /* for commands that check --svg-origin only */
} cli_getopt;
/* Builds g from the table of command cmd and starts a scan of the
 * arguments (optind 1, getopt's messages off).  --svg-origin goes into lo
 * (NULL: checked, then dropped). */
void cli_getopt_init(cli_getopt *g, const cli_opt *opts, const char *cmd,
                     plenum_load_options *lo);
/* The next option's key, as getopt_long returns it, -1 after the last; a
 * --svg-origin is taken here, and one that cannot be read is reported and
 * comes back as CLI_KEY_FAILED, which cli_opt_error turns into CLI_USAGE. */
int cli_getopt_next(cli_getopt *g, int argc, char **argv);
/* The usage error for what getopt_long returned and no case took: ':' (a
 * value missing), '?' (an unknown option, or a value given to a flag).
 * Returns CLI_USAGE. */
int cli_opt_error(const char *cmd, int c, char **argv);

/* SOURCE_DATE_EPOCH (reproducible builds' convention) into *out when it is
 * set, leaving *out alone when it is not; CLI_FAIL with the message when it
 * is not a number of seconds since 1970 up to the year 9999. */
int cli_source_date_epoch(int64_t *out);
/* s seconds as M:SS or H:MM:SS ("?" if unknown), for progress lines. */
void cli_clock_text(char *buf, size_t n, double s);

/* SIGINT and SIGTERM while a long command runs: the first is recorded and
 * calls hook (which may only set flags), so that the command stops after
 * its current step and writes what it has; a second ends the process at
 * once, leaving no temporary file.  cli_stop_release puts the earlier
 * handlers back. */
typedef struct {
	struct sigaction old_int, old_term;
} cli_stop;
void cli_stop_catch(cli_stop *saved, void (*hook)(void));
void cli_stop_release(const cli_stop *saved);
/* The signal that asked for the stop, or 0. */
int cli_stop_signal(void);

/* The width of --help: no line is longer. */
#define CLI_HELP_WIDTH 80
/* Gives an entry's help text the values known only when --help runs (a
 * default of the library, the number of cores): the command keeps such a
 * text in its table as a printf format and snprintf's it into buf with
 * those values, returning buf; it returns NULL for an entry to print as
 * it stands (where a '%' is just a '%'). */
typedef const char *(*cli_help_fill)(const cli_opt *o, char *buf, size_t n);
/* Prints the listed entries of opts to f as --help does: "  -o, --output FILE"
 * and the help from column col, wrapped at CLI_HELP_WIDTH; the help starts
 * on a line of its own when the names reach within 2 columns of col.  fill
 * may be NULL. */
void cli_opt_help(FILE *f, const cli_opt *opts, int col, cli_help_fill fill);
/* One entry the same way, with help as its text (NULL: the table's; an
 * entry with neither is not listed). */
void cli_opt_print(FILE *f, const cli_opt *o, int col, const char *help);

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
/* Parses --drills (is_max 0) or --max-drills (1) into c.  Returns CLI_OK,
 * CLI_FAIL for an unknown drill or a count of 0 (the message printed), or
 * CLI_USAGE for a count that is no number. */
int cli_drill_option(const char *cmd, int is_max, const char *text, cli_drill_choice *c);
/* Puts the choice into d (before d is validated). */
void cli_apply_drills(const cli_drill_choice *c, plenum_design *d);

/* Parses --svg-origin X,Y into lo, the load options of every design the
 * command reads; returns 0 or prints a usage error and returns CLI_USAGE. */
int cli_svg_origin(const char *cmd, const char *text, plenum_load_options *lo);

/* Loads a design, printing warnings and errors; returns CLI_OK or CLI_FAIL.
 * d must be freed by the caller either way.  opts may be NULL; it carries
 * --svg-origin (cli_svg_origin). */
int cli_load_design(const char *path, plenum_design *d, const plenum_load_options *opts);

/* The command table (main.c). */
extern const cli_command cli_commands[];

#define CLI_DEFAULT_DESIGN "designs/default.xml"

#endif
