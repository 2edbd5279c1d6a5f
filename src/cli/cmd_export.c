/* src/cli/cmd_export.c: `plenum export DESIGN -o OUT.dxf|.drl|.svg|.csv`, the
 * holes for other CAM and CAD programs (include/plenum/export.h). */
#include <getopt.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "plenum/export.h"

enum { OPT_ORIGIN = 256, OPT_UNITS };

static const cli_opt opts[] = {
	CLI_OPT_OUTPUT("FILE", "where to write (\"-\" for standard output); required"),
	CLI_OPT_FORMAT("F", "dxf, excellon, svg or csv; default from FILE's extension"),
	{"origin", 0, "O", OPT_ORIGIN, "the point that becomes 0,0 in the DXF, Excellon and CSV: "
	                               "center (the sheet centre, the design's frame; default), "
	                               "corner (the sheet's lower-left corner) or X,Y of the "
	                               "design frame with units (-4.5in,-4.5in); never mirrored"},
	{"units", 0, "U", OPT_UNITS, "Excellon: mm (METRIC, default) or in (INCH)"},
	CLI_OPT_SVG_ORIGIN,
	CLI_OPT_HELP,
	{0}};

static void help(void)
{
	printf("usage: plenum export DESIGN -o OUT.dxf|OUT.drl|OUT.svg|OUT.csv [OPTIONS]\n\n"
	       "Writes DESIGN's holes for another CAM or CAD program, at their true\n"
	       "positions, numbered as the drilling template numbers them:\n\n"
	       "  .dxf   DXF (AutoCAD R12), mm: one CIRCLE per hole of the drill's diameter,\n"
	       "         one layer per drill (DRILL_40, DRILL_2_5MM), the sheet outline on\n"
	       "         layer SHEET\n"
	       "  .drl   Excellon drill file (also .xln, .exc): a tool table T1, T2, ...\n"
	       "         smallest drill first, decimal coordinates in mm (or --units in)\n"
	       "  .svg   the sheet at 1:1 in mm with one <circle id=\"hole-N\"> per hole on\n"
	       "         one Inkscape layer per drill; plenum reads it back as the design\n"
	       "  .csv   number, id, x and y in mm and in, drill, diameter in mm and in\n\n"
	       "Options:\n");
	cli_opt_help(stdout, opts, 22, NULL);
	printf("\nAn invalid design is refused with its violations (exit 1), writing nothing.\n");
}

int cmd_export(int argc, char **argv)
{
	const char *cmd = "export", *output = NULL, *origin = "center";
	plenum_export_options o = PLENUM_EXPORT_OPTIONS_INIT;
	int have_format = 0, have_units = 0, c;
	plenum_load_options lo = PLENUM_LOAD_OPTIONS_INIT;
	cli_getopt g;
	cli_getopt_init(&g, opts, cmd, &lo);
	while ((c = cli_getopt_next(&g, argc, argv)) != -1) {
		switch (c) {
		case 'o': output = optarg; break;
		case 'h': help(); return CLI_OK;
		case CLI_KEY_FORMAT:
			if (plenum_export_format_from_string(&o.format, optarg) < 0)
				return cli_usage(cmd, "--format: %s", plenum_error_message());
			have_format = 1;
			break;
		case OPT_ORIGIN: origin = optarg; break;
		case OPT_UNITS:
			if (!strcmp(optarg, "mm"))
				o.inch = 0;
			else if (!strcmp(optarg, "in"))
				o.inch = 1;
			else
				return cli_usage(cmd, "--units: use mm or in");
			have_units = 1;
			break;
		default: return cli_opt_error(cmd, c, argv);
		}
	}
	if (optind >= argc)
		return cli_usage(cmd, "no design given");
	if (optind + 1 < argc)
		return cli_usage(cmd, "one design at a time; unexpected '%s'", argv[optind + 1]);
	if (!output)
		return cli_usage(cmd, "no output: give -o OUT.dxf, OUT.drl, OUT.svg, OUT.csv or -");
	if (!have_format) {
		if (!strcmp(output, "-"))
			return cli_usage(cmd, "-o - needs --format dxf, excellon, svg or csv");
		if (plenum_export_format_from_path(&o.format, output) < 0)
			return cli_usage(cmd, "%s", plenum_error_message());
	}
	if (have_units && o.format != PLENUM_EXPORT_EXCELLON)
		return cli_usage(cmd, "--units applies to Excellon output only (the CSV has both)");
	int corner = !strcmp(origin, "corner");
	double ox = 0, oy = 0;
	if (!corner && strcmp(origin, "center") && strcmp(origin, "centre") &&
	    cli_qty_pair(cmd, "--origin", origin, PLENUM_QTY_LENGTH, &ox, &oy))
		return CLI_USAGE;

	plenum_design d;
	int rc = CLI_OK;
	plenum_violations viol = PLENUM_VIOLATIONS_INIT;
	if (cli_load_design(argv[optind], &d, &lo) != CLI_OK) {
		rc = CLI_FAIL;
		goto done;
	}
	if (corner) {
		ox = -d.sheet.width / 2;
		oy = -d.sheet.height / 2;
	}
	o.origin_x = ox;
	o.origin_y = oy;
	if (plenum_design_validate(&d, &viol) < 0) {
		cli_lib_error();
		rc = CLI_FAIL;
		goto done;
	}
	if (viol.count || viol.dropped) {
		for (size_t k = 0; k < viol.count; k++)
			cli_error("%s", viol.items[k].message);
		if (viol.dropped)
			cli_error("... and %zu more problems", viol.dropped);
		cli_error("%s is not a valid design: nothing exported", argv[optind]);
		rc = CLI_FAIL;
		goto done;
	}
	if (plenum_export_write(output, &d, &o) < 0) {
		cli_lib_error();
		rc = CLI_FAIL;
	}
done:
	plenum_violations_free(&viol);
	plenum_design_free(&d);
	return rc;
}
