/* src/cli/cmd_calibrate.c: `plenum calibrate`, two bench measurements
 * recorded in a design (docs/physics.md): the static deflection over one
 * open hole, which fixes the jet's strength, and the ring-down with the air
 * off, which fixes the damping. */
#include <stdlib.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"

int cmd_calibrate(int argc, char **argv);

static const cli_opt opts[] = {
	{.name = "drill", .arg = "DRILL", .key = 'D', .help = "the open hole's drill",
	 .more = "A number, letter, fractional-inch or metric drill, for example '#32' (quoted: "
	         "to the shell # starts a comment), F, 1/8in or 2.5mm."},
	CLI_OPT_PRESSURE(.help = "the manometer's reading above ambient",
	                 .more = "For example 13mmH2O."),
	{.name = "deflection", .arg = "D", .unit = CLI_UNITS_LENGTH, .key = 'd',
	 .help = "rest point to where the tip settles"},
	{.name = "halving", .arg = "N", .key = 'n',
	 .help = "full swings for the amplitude to halve, air off"},
	{.name = "open-pressure", .arg = "P", .unit = CLI_UNITS_PRESSURE, .key = 'O',
	 .help = "the manometer's reading at the sheet with the valve wide open",
	 .more = "Or its low and high over the tank's cycle, P1-P2: for example 30mmH2O or "
	         "26mmH2O-32mmH2O."},
	CLI_OPT_OUTPUT(.arg = "OUT.xml", .required = 1, .help = "the calibrated design",
	               .more = "- writes it to standard output."),
	CLI_OPT_SVG_ORIGIN,
	{0}};

const cli_spec cli_spec_calibrate = {
	.name = "calibrate",
	.run = cmd_calibrate,
	.summary = "record bench measurements (deflection, ring-down) in a design",
	.usage = "DESIGN",
	.about = "Records two measurements of the built pendulum in a copy of DESIGN.  From\n"
	         "then on every command uses the jet coefficient and the quality factor they\n"
	         "give (plenum check and plenum evaluate say so).\n\n"
	         "Static deflection: tape over every hole but one, drilled with DRILL under the\n"
	         "pendulum's rest point; with the air on at pressure P above ambient (read on a\n"
	         "water manometer) the tip settles at distance D from the hole.  The spring\n"
	         "balances the jet there, k D = C A P, which gives the jet coefficient C.\n\n"
	         "Ring-down: with the air off, the swing's amplitude halves in N full swings;\n"
	         "the quality factor is then Q = sqrt((pi N / ln 2)^2 + 1/4).\n\n"
	         "It says the coefficient and the quality factor on standard error, or with\n"
	         "--json as one object on standard output (docs/json.md).\n",
	.opts = opts,
	.col = 21,
	.epilogue = "A deflection the model cannot produce (at or beyond the cone radius, or one\n"
	            "that needs more than the jet's whole momentum flux) is refused with the\n"
	            "reason.  Exit status: 0 when written, 1 when the design or a measurement is\n"
	            "at fault, 2 for a usage error.\n",
	.operands = CLI_COMPLETE_DESIGN,
	.json = 1,
};

/* A reading whose implied jet coefficient no jet could give is most often
 * a unit slip (13kPa for 13mmH2O, 6in for 6mm): the same number in each
 * other unit of its kind, and the one that gives a C nearest the derived
 * one within 0.3-1.2, if any.  *alt gets that text. */
static int unit_slip(const plenum_design *d, const plenum_calibration *cal, const char *text,
                     plenum_quantity q, double derived, char *alt, size_t n)
{
	static const char *const pressure_units[] = {"Pa", "kPa", "mmH2O", "inH2O", NULL};
	static const char *const length_units[] = {"mm", "cm", "in", "m", NULL};
	const char *const *units = q == PLENUM_QTY_PRESSURE ? pressure_units : length_units;
	char *end;
	double num = strtod(text, &end);
	if (end == text || !isfinite(num))
		return 0;
	double best = INFINITY;
	for (int i = 0; units[i]; i++) {
		if (!strcmp(units[i], end))
			continue;
		plenum_calibration c = *cal;
		double f = plenum_unit_factor(q, units[i]);
		if (!(f > 0))
			continue;
		if (q == PLENUM_QTY_PRESSURE)
			c.pressure = num * f;
		else
			c.deflection = num * f;
		double cj = plenum_calibration_coefficient(d, &c);
		if (!(cj >= PLENUM_CALIBRATION_C_LOW && cj <= PLENUM_CALIBRATION_C_HIGH))
			continue;
		double off = fabs(log(cj / derived));
		if (off < best) {
			best = off;
			snprintf(alt, n, "%.*s%s", (int)(end - text), text, units[i]);
		}
	}
	return isfinite(best);
}

int cmd_calibrate(int argc, char **argv)
{
	const char *ptext = NULL, *dtext = NULL;
	plenum_calibration cal = {0};
	int have_drill = 0, have_p = 0, have_d = 0, c;
	const char *otext = NULL;
	const char *out = NULL;
	plenum_load_options lo = PLENUM_LOAD_OPTIONS_INIT;
	cli_args args;
	cli_args_begin(&args, &cli_spec_calibrate, argc, argv, &lo);
	while ((c = cli_args_next(&args)) > 0) {
		switch (c) {
		case 'D':
			if (plenum_drill_parse(&cal.drill, optarg) < 0)
				return cli_usage("calibrate", "--drill: %s", plenum_error_message());
			have_drill = 1;
			break;
		case CLI_KEY_PRESSURE:
			if (cli_pressure("calibrate", optarg, &cal.pressure))
				return CLI_USAGE;
			ptext = optarg;
			have_p = 1;
			break;
		case 'd':
			if (cli_qty("calibrate", "--deflection", optarg, PLENUM_QTY_LENGTH, &cal.deflection))
				return CLI_USAGE;
			dtext = optarg;
			have_d = 1;
			break;
		case 'n':
			if (cli_number("calibrate", "--halving", optarg, &cal.halving))
				return CLI_USAGE;
			if (!(cal.halving > 0))
				return cli_usage("calibrate", "--halving must be a positive number of swings, "
				                 "not '%s'", optarg);
			break;
		case 'O': {
			/* P or P1-P2: a range's dash follows a unit's letter, so the
			 * split is at a dash after the first character. */
			const char *dash = strchr(optarg + (optarg[0] != 0), '-');
			char first[64];
			size_t n = dash ? (size_t)(dash - optarg) : strlen(optarg);
			if (n >= sizeof first)
				return cli_usage("calibrate", "--open-pressure: '%s' is too long", optarg);
			memcpy(first, optarg, n);
			first[n] = 0;
			if (plenum_parse_quantity(&cal.open_lo, first, PLENUM_QTY_PRESSURE) < 0 ||
			    (dash && plenum_parse_quantity(&cal.open_hi, dash + 1, PLENUM_QTY_PRESSURE) < 0))
				return cli_usage("calibrate", "--open-pressure: %s (write P, or P1-P2 for the "
				                              "low and the high over a cycle, such as "
				                              "26mmH2O-32mmH2O)", plenum_error_message());
			if (!dash)
				cal.open_hi = cal.open_lo;
			if (!(cal.open_lo > 0) || !(cal.open_hi >= cal.open_lo) || cal.open_hi > 1e7)
				return cli_usage("calibrate", "--open-pressure must lie above ambient and below "
				                              "10MPa, the low first (got '%s')", optarg);
			cal.open = 1;
			otext = optarg;
			break;
		}
		case 'o': out = optarg; break;
		}
	}
	if (c < 0)
		return args.status;
	if (optind >= argc)
		return cli_usage("calibrate", "no design given");
	if (optind + 1 < argc)
		return cli_usage("calibrate", "one design at a time (got '%s' too)", argv[optind + 1]);
	int jet = have_drill || have_p || have_d;
	if (jet && !(have_drill && have_p && have_d))
		return cli_usage("calibrate", "--drill, --pressure and --deflection are all needed for "
		                              "the static deflection");
	if (!jet && !cal.open)
		return cli_usage("calibrate", "nothing to record: give the static deflection (--drill, "
		                              "--pressure, --deflection) or --open-pressure, or both");
	if (!jet && cal.halving > 0)
		return cli_usage("calibrate", "--halving goes with the static deflection");
	cal.present = jet;
	/* The readings keep the units the maker typed them in. */
	if (ptext)
		plenum_unit_of_text(cal.pressure_unit, ptext);
	if (dtext)
		plenum_unit_of_text(cal.deflection_unit, dtext);
	if (otext)
		plenum_unit_of_text(cal.open_unit, otext);
	if (!out)
		return cli_usage("calibrate", "no output given (-o OUT.xml)");
	if (strcmp(out, "-") && plenum_format_from_path(out) != PLENUM_FORMAT_XML)
		return cli_usage("calibrate", "-o %s: the calibrated design is XML: name it OUT.xml", out);
	if (args.json && !strcmp(out, "-"))
		return cli_usage("calibrate", "--json and -o - cannot both use standard output");
	plenum_design d;
	int status = CLI_FAIL;
	if (cli_load_design(argv[optind], &d, &lo) != CLI_OK)
		goto done;
	double derived = plenum_jet_coefficient(&d);
	if (cal.open) {
		cal.open_area = plenum_design_open_area(&d);
		if (!(cal.open_area > 0)) {
			cli_error("%s: the open-valve pressure is read through the design's holes, and it "
			          "has none", argv[optind]);
			goto done;
		}
	}
	double implied = jet ? plenum_calibration_coefficient(&d, &cal) : derived;
	if (jet && cal.pressure > 0 && cal.deflection > 0 && plenum_drill_diameter(cal.drill) > 0 &&
	    !(implied >= PLENUM_CALIBRATION_C_MIN && implied <= PLENUM_CALIBRATION_C_MAX)) {
		/* What the typed pressure would do with the derived jet, k d = C A P
		 * solved for d, and the reading the maker probably meant. */
		double dia = plenum_drill_diameter(cal.drill);
		double push = derived * M_PI * dia * dia / 4 * cal.pressure /
		              plenum_pendulum_stiffness(&d.pendulum, d.air.gravity);
		char alt[64];
		if (unit_slip(&d, &cal, ptext, PLENUM_QTY_PRESSURE, derived, alt, sizeof alt))
			cli_error("%s: %s would push the tip %.3g m with the derived jet coefficient "
			          "%.3f, not %s: that needs a jet coefficient of %.3g, which no jet can "
			          "give; did you mean %s?",
			          argv[optind], ptext, push, derived, dtext, implied, alt);
		else if (unit_slip(&d, &cal, dtext, PLENUM_QTY_LENGTH, derived, alt, sizeof alt)) {
			if (!isfinite(implied))
				cli_error("%s: a deflection of %s lies beyond the jet's reach (%.1f mm from the "
				          "hole); did you mean %s?", argv[optind], dtext,
				          plenum_jet_reach(&d, dia) * 1e3, alt);
			else
				cli_error("%s: a deflection of %s at %s needs a jet coefficient of %.3g, which "
				          "no jet can give; did you mean %s?", argv[optind], dtext, ptext,
				          implied, alt);
		}
		else if (plenum_design_calibrate(&d, &cal) < 0)
			cli_error("%s: %s", argv[optind], plenum_error_message());
		goto done;
	}
	if (plenum_design_calibrate(&d, &cal) < 0) {
		cli_error("%s: %s", argv[optind], plenum_error_message());
		goto done;
	}
	if (plenum_design_save(&d, out, PLENUM_FORMAT_XML) < 0) {
		cli_lib_error();
		goto done;
	}
	double cj = plenum_jet_coefficient(&d);
	double qcd = 0.0;
	if (cal.open) {
		/* The reading pins the flow over the discharge coefficient,
		 * Q / Cd = A sqrt(2 P / rho); the prior allows the supply's
		 * flow_lo-flow_hi over the discharge's high-low. */
		double mid = 0.5 * (cal.open_lo + cal.open_hi);
		qcd = cal.open_area * sqrt(2.0 * mid / d.air.density);
		const plenum_prior *pr = &d.prior;
		double qlo = d.air.flow * pr->flow_lo / pr->discharge_hi;
		double qhi = d.air.flow * pr->flow_hi / pr->discharge_lo;
		if (!args.json)
			cli_note("open valve %s through %.1f mm2 of holes: the supply gives %.2f cfm over the "
			         "discharge coefficient (%.2f cfm at Cd %.2f)", otext, cal.open_area * 1e6,
			         qcd / (0.028316846592 / 60), qcd * d.air.discharge / (0.028316846592 / 60),
			         d.air.discharge);
		if (d.air.supply == PLENUM_SUPPLY_FLOW && (qcd < qlo || qcd > qhi))
			cli_error("warning: the reading contradicts the design's prior, which allows %.2f-%.2f "
			          "cfm over the discharge coefficient (%.2f cfm stated, %g-%g times, Cd "
			          "%g-%g): the measurement wins",
			          qlo / (0.028316846592 / 60), qhi / (0.028316846592 / 60),
			          d.air.flow / (0.028316846592 / 60), pr->flow_lo, pr->flow_hi,
			          pr->discharge_lo, pr->discharge_hi);
	}
	/* The prior's span about the derived C: the CFD study's own
	 * uncertainty (docs/cfd.md). */
	double clo = derived * d.prior.jet_lo, chi = derived * d.prior.jet_hi;
	if (jet && (cj < clo || cj > chi))
		cli_error("warning: a jet coefficient of %.3f lies outside the %.2f-%.2f that the CFD "
		          "study allows about its %.3f (docs/cfd.md): worth a second reading of the "
		          "deflection and the manometer; the measurement wins",
		          cj, clo, chi, derived);
	if (args.json) {
		char dn[PLENUM_DRILL_NAME_MAX];
		cli_json j;
		cli_json_begin(&j);
		cli_json_str(&j, "design", argv[optind]);
		cli_json_str(&j, "output", out);
		if (jet) {
			cli_json_str(&j, "drill", plenum_drill_name(dn, sizeof dn, cal.drill));
			cli_json_num(&j, "pressure_pa", cal.pressure);
			cli_json_num(&j, "deflection_m", cal.deflection);
		}
		cli_json_num(&j, "jet_coefficient", cj);
		cli_json_num(&j, "derived_jet_coefficient", derived);
		cli_json_num(&j, "discharge", d.air.discharge);
		if (cal.halving > 0) {
			cli_json_num(&j, "halving_swings", cal.halving);
			cli_json_num(&j, "quality_factor", plenum_design_quality(&d));
		}
		if (cal.open) {
			cli_json_num(&j, "open_pressure_pa", cal.open_lo);
			cli_json_num(&j, "open_pressure_high_pa", cal.open_hi);
			cli_json_num(&j, "open_area_m2", cal.open_area);
			cli_json_num(&j, "flow_over_discharge_m3_s", qcd);
		}
		cli_json_end(&j);
	} else {
		if (jet)
			cli_note("jet coefficient %.3f (%.2f times the %.3f derived for discharge %.2f)", cj,
			         cj / derived, derived, d.air.discharge);
		if (cal.halving > 0)
			cli_note("quality factor %.1f: the amplitude halves in %g swings",
			         plenum_design_quality(&d), cal.halving);
	}
	status = CLI_OK;
done:
	plenum_design_free(&d);
	return status;
}
