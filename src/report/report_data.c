/* src/report/report_data.c: the data of each of the report's figures as
 * TSV files in a folder (plenum_report_write_data), each written
 * atomically. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "report/report_internal.h"
#include "util/common_internal.h"
#include "plenum/common.h"
#include "plenum/output.h"
#include "plenum/units.h"

/* ---- the data of each figure, as TSV ---- */

typedef struct {
	const char *name;
	plenum_buf b;
} datafile;

typedef struct {
	datafile f[32];
	size_t n;
	int rc;
} datafiles;

static plenum_buf *df_new(datafiles *fs, const char *name, const char *header)
{
	datafile *f = &fs->f[fs->n++];
	f->name = name;
	memset(&f->b, 0, sizeof f->b);
	if (fs->rc == 0 && plenum_buf_puts(&f->b, header) < 0)
		fs->rc = PLENUM_ENOMEM;
	return &f->b;
}

/* Appends the numbers v[0..n) tab-separated, then a newline. */
static void df_row(datafiles *fs, plenum_buf *b, const double *v, size_t n)
{
	char num[40];
	for (size_t i = 0; i < n && fs->rc == 0; i++) {
		if (isnan(v[i]))
			snprintf(num, sizeof num, "nan");
		else
			plenum_format_number(num, sizeof num, v[i]);
		if (plenum_buf_printf(b, "%s%s", i ? "\t" : "", num) < 0)
			fs->rc = PLENUM_ENOMEM;
	}
	if (fs->rc == 0 && plenum_buf_puts(b, "\n") < 0)
		fs->rc = PLENUM_ENOMEM;
}

static void kv_num(datafiles *fs, plenum_buf *b, const char *key, double v, const char *unit)
{
	char num[40];
	if (isnan(v))
		snprintf(num, sizeof num, "nan");
	else
		plenum_format_number(num, sizeof num, v);
	if (fs->rc == 0 && plenum_buf_printf(b, "%s\t%s\t%s\n", key, num, unit) < 0)
		fs->rc = PLENUM_ENOMEM;
}

static void kv_str(datafiles *fs, plenum_buf *b, const char *key, const char *v, const char *unit)
{
	if (fs->rc == 0 && plenum_buf_printf(b, "%s\t%s\t%s\n", key, v, unit) < 0)
		fs->rc = PLENUM_ENOMEM;
}

static void df_histogram(datafiles *fs, const char *name, const char *unit,
                         const plenum_histogram *h)
{
	char header[128];
	snprintf(header, sizeof header, "bin_lo_%s\tbin_hi_%s\tcount\tnormal_fit\n", unit, unit);
	plenum_buf *b = df_new(fs, name, header);
	for (size_t i = 0; i < h->bins; i++) {
		double lo = h->lo + (double)i * h->width;
		double v[4] = {lo, lo + h->width, (double)h->counts[i],
		               plenum_histogram_normal(h, lo + 0.5 * h->width)};
		df_row(fs, b, v, 4);
	}
}

static void design_summary_rows(datafiles *fs, plenum_buf *b, const plenum_report *r)
{
	const plenum_design *d = &r->d;
	const plenum_eval_result *e = &r->s.eval;
	kv_str(fs, b, "design", d->name, "");
	kv_str(fs, b, "design_path", r->design_path, "");
	kv_num(fs, b, "holes", (double)d->nholes, "");
	kv_num(fs, b, "valid", r->s.violations ? 0 : 1, "");
	kv_num(fs, b, "violations", (double)r->s.violations, "");
	kv_num(fs, b, "objective", e->objective, "");
	kv_num(fs, b, "coverage", e->coverage, "");
	kv_num(fs, b, "entropy", e->entropy, "");
	kv_num(fs, b, "lyapunov", e->lyapunov, "1/s");
	kv_num(fs, b, "zero_one", e->zero_one, "");
	kv_num(fs, b, "chaotic_fraction", e->chaotic_fraction, "");
	kv_num(fs, b, "free_swing_fraction", e->free_swing_fraction, "");
	kv_num(fs, b, "plenum_pressure_pa", e->plenum_pressure, "Pa");
	kv_num(fs, b, "releases", e->releases, "");
	kv_num(fs, b, "eval_duration", e->duration, "s");
	kv_num(fs, b, "eval_dt", e->dt, "s");
	kv_num(fs, b, "seed", (double)e->seed, "");
	kv_str(fs, b, "model", plenum_model_kind_to_string(r->o.model), "");
	kv_str(fs, b, "integrator", plenum_model_kind_integrator(r->o.model), "");
	kv_num(fs, b, "dt", r->dt, "s");
	kv_num(fs, b, "pendulum_length", d->pendulum.length, "m");
	kv_num(fs, b, "pendulum_mass", d->pendulum.mass, "kg");
	kv_num(fs, b, "cone_radius", d->pendulum.cone_radius, "m");
	kv_num(fs, b, "cone_half_angle", d->pendulum.cone_half_angle, "rad");
	kv_num(fs, b, "gravity", d->air.gravity, "m/s^2");
	kv_str(fs, b, "supply", plenum_supply_to_string(d->air.supply), "");
	kv_num(fs, b, "plenum_pressure_given", d->air.plenum_pressure, "Pa");
	kv_num(fs, b, "ambient_pressure", d->air.ambient_pressure, "Pa");
	kv_num(fs, b, "air_density", d->air.density, "kg/m^3");
	if (d->air.supply == PLENUM_SUPPLY_FLOW) {
		kv_num(fs, b, "flow", d->air.flow, "m^3/s");
		kv_num(fs, b, "discharge", d->air.discharge, "");
	}
	kv_str(fs, b, "region", plenum_region_shape_to_string(d->region.shape), "");
	if (d->region.shape == PLENUM_REGION_DISC) {
		kv_num(fs, b, "region_radius", d->region.radius, "m");
	} else {
		kv_num(fs, b, "region_width", d->region.width, "m");
		kv_num(fs, b, "region_height", d->region.height, "m");
	}
	kv_num(fs, b, "sheet_width", d->sheet.width, "m");
	kv_num(fs, b, "sheet_height", d->sheet.height, "m");
	kv_num(fs, b, "min_spacing", d->min_spacing, "m");
	{
		/* the codes of the smallest and the largest listed drill (drill.h) */
		int by[PLENUM_DRILL_CODE_MAX];
		size_t nd = plenum_drill_set_by_diameter(&d->drills, by);
		kv_num(fs, b, "drill_small", nd ? by[0] : 0, "");
		kv_num(fs, b, "drill_large", nd ? by[nd - 1] : 0, "");
	}
	kv_num(fs, b, "small_swing_period", plenum_model_period(r->m), "s");
}

static void design_data(datafiles *fs, const plenum_report *r)
{
	const plenum_report_summary *s = &r->s;
	plenum_buf *b = df_new(fs, "summary.tsv", "key\tvalue\tunit\n");
	design_summary_rows(fs, b, r);
	kv_num(fs, b, "release", s->release + 1, "");
	kv_num(fs, b, "release_x", s->x0, "m");
	kv_num(fs, b, "release_y", s->y0, "m");
	kv_num(fs, b, "duration", r->o.duration, "s");
	kv_num(fs, b, "sample", r->ss, "s");
	kv_num(fs, b, "period", s->period, "s");
	for (int p = 0; p < PLENUM_REPORT_PORTIONS; p++) {
		char key[32];
		snprintf(key, sizeof key, "period_%d", p + 1);
		kv_num(fs, b, key, s->periods[p], "s");
	}
	kv_num(fs, b, "radial_step_mean", s->dr_mean, "m");
	kv_num(fs, b, "radial_step_sd", s->dr_sd, "m");
	kv_num(fs, b, "long_duration", r->o.long_duration, "s");
	kv_num(fs, b, "long_sample", r->ls, "s");
	kv_num(fs, b, "long_samples", (double)s->long_samples, "");
	kv_num(fs, b, "energy_drift", s->drift, "");
	kv_num(fs, b, "x_mean", s->x_mean, "m");
	kv_num(fs, b, "x_sd", s->x_sd, "m");
	kv_num(fs, b, "y_mean", s->y_mean, "m");
	kv_num(fs, b, "y_sd", s->y_sd, "m");
	kv_num(fs, b, "butterfly_duration", r->o.butterfly, "s");
	kv_num(fs, b, "butterfly_offset", r->o.offset, "m");
	kv_num(fs, b, "diverge_distance", r->o.diverge, "m");
	kv_num(fs, b, "divergence", s->divergence, "s");
	kv_num(fs, b, "entries_a", (double)s->entries_a, "");
	kv_num(fs, b, "entries_b", (double)s->entries_b, "");
	kv_num(fs, b, "mean_jet_power", s->mean_jet_power, "W");
	kv_num(fs, b, "mean_damping_power", s->mean_damping_power, "W");
	kv_num(fs, b, "power_balance", s->mean_jet_power - s->mean_damping_power, "W");
	kv_num(fs, b, "own_energy_start", s->own_energy_start, "J");
	kv_num(fs, b, "own_energy_end", s->own_energy_end, "J");

	b = df_new(fs, "fig06_layout.tsv", "id\tx_m\ty_m\tdrill\tdiameter_m\n");
	for (size_t i = 0; i < r->d.nholes; i++) {
		const plenum_hole *h = &r->d.holes[i];
		double v[5] = {h->id, h->x, h->y, h->drill, plenum_hole_diameter(h)};
		df_row(fs, b, v, 5);
	}
	b = df_new(fs, "releases.tsv",
	           "release\tx0_m\ty0_m\treach_m\tcoverage\tentropy\tlyapunov_per_s\tzero_one\t"
	           "chaos\tchaotic\tfree_swing\tscore\n");
	for (unsigned k = 0; k < r->eo.releases; k++) {
		const plenum_eval_release *e = &r->rel[k];
		double v[12] = {k + 1,      e->x0,    e->y0,    e->reach,   e->coverage,   e->entropy,
		                e->lyapunov, e->zero_one, e->chaos, e->chaotic, e->free_swing, e->score};
		df_row(fs, b, v, 12);
	}
	b = df_new(fs, "fig06_trajectories.tsv", "release\tt_s\tx_m\ty_m\n");
	for (int k = 0; k < PLENUM_REPORT_RELEASES; k++)
		for (size_t i = 0; i < r->ft[k].n; i++) {
			double v[4] = {k + 1, r->ft[k].t[i], r->ft[k].x[i], r->ft[k].y[i]};
			df_row(fs, b, v, 4);
		}
	b = df_new(fs, "fig07_radial.tsv", "t_s\tr_m\n");
	for (size_t i = 0; i < r->run.n; i += per_second(r)) {
		double v[2] = {r->run.t[i], r->r[i]};
		df_row(fs, b, v, 2);
	}
	df_histogram(fs, "fig08_radial_steps.tsv", "m", &r->hdr);
	b = df_new(fs, "fig09_positions.tsv", "t_s\tx_m\ty_m\n");
	for (size_t i = 0; i < r->lr.n; i++) {
		double v[3] = {r->lr.t[i], r->lr.x[i], r->lr.y[i]};
		df_row(fs, b, v, 3);
	}
	df_histogram(fs, "fig09_x_histogram.tsv", "m", &r->hx);
	df_histogram(fs, "fig09_y_histogram.tsv", "m", &r->hy);
	b = df_new(fs, "fig10_butterfly.tsv", "t_s\tr_a_m\tr_b_m\tdistance_m\n");
	size_t n = r->ba.n < r->bb.n ? r->ba.n : r->bb.n;
	for (size_t i = 0; i < n; i++) {
		double v[4] = {r->ba.t[i], plenum_trajectory_r(&r->ba, i), plenum_trajectory_r(&r->bb, i),
		               hypot(r->ba.x[i] - r->bb.x[i], r->ba.y[i] - r->bb.y[i])};
		df_row(fs, b, v, 4);
	}
	b = df_new(fs, "table1_interactions.tsv", "start\tevent\tt_s\thole\tx_m\ty_m\tbefore_divergence\n");
	double until = s->divergence >= 0.0 ? s->divergence : r->o.butterfly;
	for (int w = 0; w < 2; w++) {
		const plenum_events *ev = w ? &r->eb : &r->ea;
		for (size_t i = 0; i < ev->n && fs->rc == 0; i++) {
			const plenum_event *e = &ev->items[i];
			char num[4][40];
			if (plenum_buf_printf(b, "%c\t%s\t%s\t%d\t%s\t%s\t%d\n", w ? 'b' : 'a',
			                      plenum_event_kind_to_string(e->kind),
			                      plenum_format_number(num[0], 40, e->t), e->hole_id,
			                      plenum_format_number(num[1], 40, e->x),
			                      plenum_format_number(num[2], 40, e->y), e->t <= until) < 0)
				fs->rc = PLENUM_ENOMEM;
		}
	}
	b = df_new(fs, "fig11_spectra.tsv", "portion\tt_start_s\tt_end_s\tfrequency_hz\tpower_m2\n");
	for (int p = 0; p < PLENUM_REPORT_PORTIONS; p++) {
		const plenum_spectrum *sp = &r->spec[p];
		for (size_t k = 0; k < sp->n; k++) {
			double v[5] = {p + 1, r->run.t[r->plo[p]], r->run.t[r->phi[p] - 1], sp->frequency[k],
			               sp->power[k]};
			df_row(fs, b, v, 5);
		}
	}
	const energy_budget *eb = &r->eb_run;
	b = df_new(fs, "energy.tsv",
	           "t_s\tenergy_j\town_energy_j\tp_jets_w\tp_damping_w\twork_jets_j\twork_damping_j\n");
	for (size_t i = 0; i < eb->n; i++) {
		double v[7] = {eb->t[i], eb->e[i], eb->own[i], eb->pj[i], eb->pd[i], eb->wj[i], eb->wd[i]};
		df_row(fs, b, v, 7);
	}
}

static void track_data(datafiles *fs, const plenum_report *r)
{
	const plenum_tracked_run *tr = &r->tr;
	const plenum_report_summary *s = &r->s;
	const char *u = tr->metric ? "m" : "px";
	char header[128];
	plenum_buf *b = df_new(fs, "summary.tsv", "key\tvalue\tunit\n");
	kv_str(fs, b, "track_path", r->track_path, "");
	kv_num(fs, b, "rows", (double)tr->rows, "");
	kv_num(fs, b, "positions", (double)tr->n, "");
	kv_num(fs, b, "missing", (double)tr->missing, "");
	kv_num(fs, b, "interval", tr->interval, "s");
	kv_num(fs, b, "mean_r", s->track_mean_r, u);
	kv_num(fs, b, "max_r", s->track_max_r, u);
	kv_num(fs, b, "x_mean", s->tx_mean, u);
	kv_num(fs, b, "x_sd", s->tx_sd, u);
	kv_num(fs, b, "y_mean", s->ty_mean, u);
	kv_num(fs, b, "y_sd", s->ty_sd, u);
	kv_num(fs, b, "radial_step_mean", s->tdr_mean, u);
	kv_num(fs, b, "radial_step_sd", s->tdr_sd, u);
	if (r->has_design) {
		design_summary_rows(fs, b, r);
		kv_num(fs, b, "compare_x0", s->sim_x0, "m");
		kv_num(fs, b, "compare_y0", s->sim_y0, "m");
		kv_num(fs, b, "compare_duration", r->o.duration, "s");
		kv_num(fs, b, "compare_samples", (double)r->cr.n, "");
		kv_num(fs, b, "ks_d", s->ks.d, "");
		kv_num(fs, b, "ks_p", s->ks.p, "");
		kv_num(fs, b, "ks_at", s->ks.x, "m");
		kv_num(fs, b, "drive_resolved", (double)s->drive_resolved, "");
		if (s->drive_resolved) {
			kv_num(fs, b, "speed_frames", (double)s->track_speeds, "");
			kv_num(fs, b, "speed_rms", s->track_speed_rms, "m/s");
			kv_num(fs, b, "energy_first_third", s->track_energy_first, "J");
			kv_num(fs, b, "energy_last_third", s->track_energy_last, "J");
			kv_num(fs, b, "damping_q", s->track_q, "");
			kv_num(fs, b, "damping_q_measured", (double)s->track_q_measured, "");
			kv_num(fs, b, "damping_power", s->track_damping_power, "W");
		}
	}
	snprintf(header, sizeof header, "frame\tt_s\tx_%s\ty_%s\n", u, u);
	b = df_new(fs, "fig03_positions.tsv", header);
	for (size_t i = 0; i < tr->n; i++) {
		double v[4] = {(double)tr->frame[i], tr->t[i], tr->x[i], tr->y[i]};
		df_row(fs, b, v, 4);
	}
	snprintf(header, sizeof header, "frame\tt_s\tr_%s\n", u);
	b = df_new(fs, "fig04_radial.tsv", header);
	for (size_t i = 0; i < tr->n; i++) {
		double v[3] = {(double)tr->frame[i], tr->t[i], tr->r[i]};
		df_row(fs, b, v, 3);
	}
	df_histogram(fs, "track_x_histogram.tsv", u, &r->thx);
	df_histogram(fs, "track_y_histogram.tsv", u, &r->thy);
	df_histogram(fs, "track_radial_steps.tsv", u, &r->thdr);
	if (!s->compared)
		return;
	b = df_new(fs, "compare_radial.tsv",
	           "bin_lo_m\tbin_hi_m\tmeasured_count\tsimulated_count\tmeasured_density_per_m\t"
	           "simulated_density_per_m\n");
	for (size_t i = 0; i < r->hm.bins; i++) {
		double lo = r->hm.lo + (double)i * r->hm.width;
		double v[6] = {lo, lo + r->hm.width, (double)r->hm.counts[i], (double)r->hs.counts[i],
		               (double)r->hm.counts[i] / ((double)r->hm.total * r->hm.width),
		               (double)r->hs.counts[i] / ((double)r->hs.total * r->hs.width)};
		df_row(fs, b, v, 6);
	}
	b = df_new(fs, "compare_simulated.tsv", "t_s\tx_m\ty_m\tr_m\n");
	for (size_t i = 0; i < r->cr.n; i++) {
		double v[4] = {r->cr.t[i], r->cr.x[i], r->cr.y[i], r->sr[i]};
		df_row(fs, b, v, 4);
	}
}

int plenum_report_write_data(const plenum_report *r, const char *dir)
{
	datafiles fs;
	plenum_atomic_file af[32];
	size_t opened = 0;
	struct stat st;
	int rc = 0;
	memset(&fs, 0, sizeof fs);
	for (size_t i = 0; i < 32; i++)
		af[i] = (plenum_atomic_file)PLENUM_ATOMIC_FILE_INIT;
	locale_t old = plenum_c_locale_push();
	if (r->full)
		design_data(&fs, r);
	else
		track_data(&fs, r);
	plenum_c_locale_pop(old);
	if (fs.rc < 0) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	if (mkdir(dir, 0777) < 0 && errno != EEXIST) {
		rc = plenum_error(PLENUM_EIO, "%s: cannot make the folder: %s", dir, strerror(errno));
		goto done;
	}
	if (stat(dir, &st) < 0 || !S_ISDIR(st.st_mode)) {
		rc = plenum_error(PLENUM_EIO, "%s: not a folder", dir);
		goto done;
	}
	/* Every file goes to its temporary first; only when all are written
	 * are they renamed into place, so a failure changes none. */
	for (size_t i = 0; i < fs.n && rc == 0; i++) {
		plenum_buf path = PLENUM_BUF_INIT;
		if (plenum_buf_printf(&path, "%s/%s", dir, fs.f[i].name) < 0)
			rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		else if ((rc = plenum_atomic_open(&af[i], path.data)) == 0) {
			opened = i + 1;
			if (fs.f[i].b.len && fwrite(fs.f[i].b.data, 1, fs.f[i].b.len, af[i].f) != fs.f[i].b.len)
				rc = plenum_error(PLENUM_EIO, "%s: %s", path.data, strerror(errno));
		}
		plenum_buf_free(&path);
	}
	for (size_t i = 0; i < opened && rc == 0; i++)
		rc = plenum_atomic_flush(&af[i]);
	for (size_t i = 0; i < opened; i++) {
		if (rc == 0)
			rc = plenum_atomic_commit(&af[i]);
		else
			plenum_atomic_abort(&af[i]);
	}
done:
	for (size_t i = 0; i < fs.n; i++)
		plenum_buf_free(&fs.f[i].b);
	return rc;
}
