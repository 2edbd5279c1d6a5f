/* src/cli/main.c: `plenum COMMAND [OPTIONS] [ARGS]`, a table of commands in
 * the manner of libgit2's CLI, one cmd_<name>.c per command. */
#include <signal.h>
#include <stdio.h>
#include <unistd.h>
#include <string.h>
#include "cli.h"

int cmd_random(int argc, char **argv);
int cmd_check(int argc, char **argv);
int cmd_convert(int argc, char **argv);
int cmd_simulate(int argc, char **argv);
int cmd_evaluate(int argc, char **argv);
int cmd_optimise(int argc, char **argv);
int cmd_template(int argc, char **argv);
int cmd_gcode(int argc, char **argv);
int cmd_export(int argc, char **argv);
int cmd_report(int argc, char **argv);
int cmd_track(int argc, char **argv);
int cmd_calibrate(int argc, char **argv);
int cmd_study(int argc, char **argv);

const cli_command cli_commands[] = {
	{"random", cmd_random, "write a random valid layout (seeded)"},
	{"check", cmd_check, "validate designs: spacing, region, drills, parameters"},
	{"convert", cmd_convert, "convert a design between xml and tsv (svg in)"},
	{"simulate", cmd_simulate, "simulate one trajectory: data or a plot"},
	{"evaluate", cmd_evaluate, "score the chaotic coverage J of designs"},
	{"optimise", cmd_optimise, "search hole positions and drills for the highest J"},
	{"template", cmd_template, "the 1:1 drilling template: pdf, svg, png"},
	{"gcode", cmd_gcode, "CNC drilling program (linuxcnc, grbl, generic)"},
	{"export", cmd_export, "the holes for other CAM: dxf, excellon, svg, csv"},
	{"report", cmd_report, "a PDF of the paper's analyses for a design or a tracked run"},
	{"track", cmd_track, "tip positions from video frames (PGM)"},
	{"calibrate", cmd_calibrate, "record bench measurements (deflection, ring-down) in a design"},
	{"study", cmd_study, "a design-space study over hole count, spacing, drills...; MPI"},
	{NULL, NULL, NULL}
};

/* plenum's own options, which main takes as the first argument, and
 * --svg-origin, which every command that reads designs takes. */
static const cli_opt opts[] = {
	CLI_OPT_HELP,
	{"version", 0, NULL, 'V', "show the version"},
	CLI_OPT_SVG_ORIGIN,
	{0}};

static void usage(FILE *f)
{
	fprintf(f, "usage: plenum COMMAND [OPTIONS] [ARGS]\n\n"
	           "Design and make the top sheet of a pneumatic chaotic pendulum.\n\n"
	           "Commands:\n");
	for (const cli_command *c = cli_commands; c->name; c++)
		fprintf(f, "  %-10s %s\n", c->name, c->summary);
	fprintf(f, "\nOptions:\n");
	cli_opt_help(f, opts, 22, NULL);
	fprintf(f, "\n`plenum COMMAND --help` describes a command's options.\n"
	           "Exit status: 0 success, 1 bad input or invalid design, 2 usage error.\n");
}

static void on_signal(int sig)
{
	plenum_atomic_cleanup_signal();
	signal(sig, SIG_DFL);
	raise(sig);
}

int main(int argc, char **argv)
{
	/* A buffer that holds any help text whole, so that a failing standard
	 * output fails at the flush that reports it, with its reason, rather
	 * than half-way through a printf that loses it. */
	static char outbuf[1 << 16];
	if (!isatty(STDOUT_FILENO))
		setvbuf(stdout, outbuf, _IOFBF, sizeof outbuf);
	if (argc < 2) {
		usage(stderr);
		return CLI_USAGE;
	}
	if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
		usage(stdout);
		return cli_finish_stdout();
	}
	if (!strcmp(argv[1], "--version")) {
		printf("plenum %s\n", PLENUM_VERSION);
		return cli_finish_stdout();
	}
	/* Commands that stop cleanly on a signal install their own handlers;
	 * for the rest, an interrupted write leaves no temporary file behind. */
	signal(SIGINT, on_signal);
	signal(SIGTERM, on_signal);
	for (const cli_command *c = cli_commands; c->name; c++) {
		if (strcmp(c->name, argv[1]))
			continue;
		int status = c->run(argc - 1, argv + 1);
		/* A command whose output was lost has failed, whatever it did. */
		if (cli_finish_stdout() != CLI_OK && status == CLI_OK)
			status = CLI_FAIL;
		return status;
	}
	cli_error("unknown command '%s'; `plenum --help` lists the commands", argv[1]);
	return CLI_USAGE;
}
