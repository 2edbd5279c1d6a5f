/* src/util/stats.c: the normal CDF and Kolmogorov-Smirnov statistics (see
 * plenum/stats.h; Numerical Recipes, 3rd ed., 6.14.12-13 for the two series
 * of Kolmogorov's distribution and 14.3.3 for the two-sample test). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "plenum/common.h"
#include "plenum/stats.h"

double plenum_normal_cdf(double x, double mean, double sd)
{
	return 0.5 * erfc(-(x - mean) / (sd * M_SQRT2));
}

double plenum_kolmogorov_q(double lambda)
{
	if (!(lambda > 0.0))
		return 1.0;
	if (lambda < 1.18) {
		/* 1 - sqrt(2 pi)/lambda sum exp(-(2j-1)^2 pi^2 / (8 lambda^2)),
		 * which converges fast where the alternating series does not. */
		double y = exp(-M_PI * M_PI / (8.0 * lambda * lambda));
		double y8 = pow(y, 8.0);
		double s = y * (1.0 + y8 * (1.0 + y8 * y8 * (1.0 + y8 * y8 * y8)));
		return 1.0 - sqrt(2.0 * M_PI) / lambda * s;
	}
	double x = exp(-2.0 * lambda * lambda);
	return 2.0 * (x - pow(x, 4.0) + pow(x, 9.0) - pow(x, 16.0));
}

static int cmp_double(const void *pa, const void *pb)
{
	double a = *(const double *)pa, b = *(const double *)pb;
	return (a > b) - (a < b);
}

/* A sorted copy of the finite-or-infinite (not NaN) samples. */
static double *sorted(const double *v, size_t n, size_t *kept)
{
	double *s = malloc((n ? n : 1) * sizeof *s);
	size_t k = 0;
	if (!s)
		return NULL;
	for (size_t i = 0; i < n; i++)
		if (!isnan(v[i]))
			s[k++] = v[i];
	qsort(s, k, sizeof *s, cmp_double);
	*kept = k;
	return s;
}

static double p_value(double d, double ne)
{
	double sn = sqrt(ne);
	return plenum_kolmogorov_q((sn + 0.12 + 0.11 / sn) * d);
}

int plenum_ks_two_sample(plenum_ks_result *out, const double *a, size_t na, const double *b,
                         size_t nb)
{
	double *sa = NULL, *sb = NULL;
	size_t ka = 0, kb = 0;
	int rc = 0;
	memset(out, 0, sizeof *out);
	sa = sorted(a, na, &ka);
	sb = sorted(b, nb, &kb);
	if (!sa || !sb) {
		rc = plenum_error(PLENUM_ENOMEM, "out of memory");
		goto done;
	}
	if (ka == 0 || kb == 0) {
		rc = plenum_error(PLENUM_EINPUT, "a Kolmogorov-Smirnov test needs two non-empty samples");
		goto done;
	}
	size_t i = 0, j = 0;
	double best = 0.0, where = sa[0] < sb[0] ? sa[0] : sb[0];
	while (i < ka && j < kb) {
		double x = sa[i] < sb[j] ? sa[i] : sb[j];
		while (i < ka && sa[i] == x)
			i++;
		while (j < kb && sb[j] == x)
			j++;
		double gap = fabs((double)i / (double)ka - (double)j / (double)kb);
		if (gap > best) {
			best = gap;
			where = x;
		}
	}
	out->d = best;
	out->x = where;
	out->na = ka;
	out->nb = kb;
	out->ne = (double)ka * (double)kb / (double)(ka + kb);
	out->p = p_value(best, out->ne);
done:
	free(sa);
	free(sb);
	return rc;
}

int plenum_ks_normal(plenum_ks_result *out, const double *v, size_t n, double mean, double sd)
{
	size_t k = 0;
	int rc = 0;
	memset(out, 0, sizeof *out);
	if (!(sd > 0.0) || !isfinite(sd) || !isfinite(mean))
		return plenum_error(PLENUM_EINPUT, "a normal distribution needs a finite mean and sd > 0");
	double *s = sorted(v, n, &k);
	if (!s)
		return plenum_error(PLENUM_ENOMEM, "out of memory");
	if (k == 0) {
		rc = plenum_error(PLENUM_EINPUT, "a Kolmogorov-Smirnov test needs a non-empty sample");
		goto done;
	}
	double best = 0.0, where = s[0];
	for (size_t i = 0; i < k; i++) {
		double f = plenum_normal_cdf(s[i], mean, sd);
		double lo = f - (double)i / (double)k, hi = (double)(i + 1) / (double)k - f;
		double gap = lo > hi ? lo : hi;
		if (gap > best) {
			best = gap;
			where = s[i];
		}
	}
	out->d = best;
	out->x = where;
	out->na = k;
	out->ne = (double)k;
	out->p = p_value(best, out->ne);
done:
	free(s);
	return rc;
}
