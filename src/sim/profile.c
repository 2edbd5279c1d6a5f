/* src/sim/profile.c: the jet's push on the cone across the offset, as the
 * CFD study computed it (docs/cfd.md, data/jet-force.tsv): the lateral
 * force over A dP of one #32 hole's jet, the cone's apex 5 mm above the
 * sheet, at 13 offsets from the hole's axis, at 130 Pa and at 1500 Pa.
 *
 * Between the offsets it is the monotone piecewise cubic of Fritsch and
 * Carlson (SIAM J. Numer. Anal. 17, 238, 1980), with the slopes of
 * Fritsch and Butland (SIAM J. Sci. Stat. Comput. 5, 300, 1984): it never
 * overshoots the computed points, and the force and its slope are
 * continuous.  Between the two pressures the points are interpolated in
 * log dP (and held outside them).  The cubic is carried in PLENUM_PROFILE_CELLS
 * cells of 0.01 r_cone, each inside one interval between offsets (every
 * offset is a multiple of 0.01), so that a cell's polynomial is the
 * interval's and one look-up finds it.  What the model evaluates is that
 * cubic over the offset, cell by cell (plenum_profile_at_). */
#include <math.h>
#include <string.h>
#include "sim/model_internal.h"

/* rho / r_cone of the computed offsets (the rows used_for fit). */
static const double knot_s[PLENUM_PROFILE_KNOTS] = {0.00, 0.04, 0.08, 0.13, 0.26, 0.39, 0.52,
                                                     0.65, 0.78, 0.91, 1.04, 1.17, 1.30};
/* F / (A dP) there, at 130 Pa and at 1500 Pa.  Two are set, not read:
 * at the axis the push is 0 by symmetry (the study computes -0.0037 and
 * -0.0078, its noise), and at 1.30 r_cone, the last offset, it is taken
 * as 0 with a flat end, where the study computes 0.0073 and 0.0143
 * (1.3 % and 2.4 % of the plateau): the profile ends where the study does. */
static const double knot_lo[PLENUM_PROFILE_KNOTS] = {0.0,    0.2865, 0.4312, 0.5340, 0.5379,
                                                      0.5472, 0.5369, 0.5120, 0.4729, 0.4032,
                                                      0.3067, 0.1215, 0.0};
static const double knot_hi[PLENUM_PROFILE_KNOTS] = {0.0,    0.3169, 0.4683, 0.5755, 0.5832,
                                                      0.5851, 0.5684, 0.5371, 0.5073, 0.4153,
                                                      0.3482, 0.1287, 0.0};
#define P_LO 130.0
#define P_HI 1500.0

double plenum_jet_profile_knot(int k, double dp, double *s)
{
	if (k < 0 || k >= PLENUM_PROFILE_KNOTS)
		return NAN;
	if (s)
		*s = knot_s[k];
	double w = log(dp / P_LO) / log(P_HI / P_LO);
	w = w > 0.0 ? (w < 1.0 ? w : 1.0) : 0.0;
	return (1.0 - w) * knot_lo[k] + w * knot_hi[k];
}

/* The slopes at the offsets: the weighted harmonic mean of the secants on
 * either side where they agree in sign, else 0; at the axis the
 * three-point end formula kept to the secant's sign and to three times
 * it; flat at the last offset. */
static void slopes(const double *y, double *d)
{
	enum { N = PLENUM_PROFILE_KNOTS };
	double h[N - 1], del[N - 1];
	for (int k = 0; k < N - 1; k++) {
		h[k] = knot_s[k + 1] - knot_s[k];
		del[k] = (y[k + 1] - y[k]) / h[k];
	}
	for (int k = 1; k < N - 1; k++) {
		if (del[k - 1] * del[k] <= 0.0) {
			d[k] = 0.0;
			continue;
		}
		double w1 = 2.0 * h[k] + h[k - 1], w2 = h[k] + 2.0 * h[k - 1];
		d[k] = (w1 + w2) / (w1 / del[k - 1] + w2 / del[k]);
	}
	double e = ((2.0 * h[0] + h[1]) * del[0] - h[0] * del[1]) / (h[0] + h[1]);
	if (e * del[0] <= 0.0)
		e = 0.0;
	else if (del[0] * del[1] <= 0.0 && fabs(e) > 3.0 * fabs(del[0]))
		e = 3.0 * del[0];
	d[0] = e;
	d[N - 1] = 0.0;
}

void plenum_profile_build_(double dp, double norm, double (*cell)[4], double *tail)
{
	enum { N = PLENUM_PROFILE_KNOTS };
	double y[N], d[N];
	for (int k = 0; k < N; k++)
		y[k] = plenum_jet_profile_knot(k, dp, NULL) / norm;
	slopes(y, d);
	const double hc = 1.0 / PLENUM_PROFILE_PER_RC; /* a cell's width in r_cone */
	int iv = 0;
	for (int c = 0; c < PLENUM_PROFILE_CELLS; c++) {
		double a = c * hc;
		while (iv < N - 2 && !(a + 0.5 * hc < knot_s[iv + 1]))
			iv++;
		double h = knot_s[iv + 1] - knot_s[iv];
		/* The interval's cubic in x = (s - s_iv) / h, then in the cell's
		 * own t = (s - a) / hc: x = x0 + r t. */
		double a0 = y[iv], a1 = h * d[iv];
		double a2 = 3.0 * (y[iv + 1] - y[iv]) - 2.0 * h * d[iv] - h * d[iv + 1];
		double a3 = 2.0 * (y[iv] - y[iv + 1]) + h * d[iv] + h * d[iv + 1];
		double x0 = (a - knot_s[iv]) / h, r = hc / h;
		cell[c][0] = a0 + x0 * (a1 + x0 * (a2 + x0 * a3));
		cell[c][1] = r * (a1 + x0 * (2.0 * a2 + x0 * 3.0 * a3));
		cell[c][2] = r * r * (a2 + x0 * 3.0 * a3);
		cell[c][3] = r * r * r * a3;
	}
	/* What the model carries, cell by cell: psi(u) = phi(u) / u, u in
	 * cells, so that the push along (dx, dy) needs no division by rho.
	 * Over the first interval psi is the quadratic c1 + c2 t + c3 t^2
	 * (phi(0) = 0), which the cubic Hermite of its ends' values and
	 * slopes reproduces; beyond it, the Hermite of phi / u differs from
	 * phi's cubic over u by less than 1e-5 of the jet's whole push
	 * (test_model: 7.2e-6). */
	for (int c = PLENUM_PROFILE_CELLS - 1; c >= 0; c--) {
		const double *q = cell[c];
		double pa = q[0], da = q[1];
		double pb = q[0] + q[1] + q[2] + q[3], db = q[1] + 2.0 * q[2] + 3.0 * q[3];
		double ua = c, ub = c + 1.0;
		double va = c ? pa / ua : q[1], sa = c ? (da * ua - pa) / (ua * ua) : q[2];
		double vb = pb / ub, sb = (db * ub - pb) / (ub * ub);
		cell[c][0] = va;
		cell[c][1] = sa;
		cell[c][2] = 3.0 * (vb - va) - 2.0 * sa - sb;
		cell[c][3] = 2.0 * (va - vb) + sa + sb;
	}
	/* The integral over each cell of phi = (c + t) psi(t), from the last
	 * inward: tail[c] is that of the cells from c on, in cell widths. */
	tail[PLENUM_PROFILE_CELLS] = 0.0;
	for (int c = PLENUM_PROFILE_CELLS - 1; c >= 0; c--)
		tail[c] = tail[c + 1] + plenum_profile_integral_(cell[c], c, 1.0);
}

double plenum_jet_profile(double dp, double s)
{
	double cell[PLENUM_PROFILE_CELLS][4], tail[PLENUM_PROFILE_CELLS + 1];
	plenum_profile_build_(dp, PLENUM_JET_C_CFD, cell, tail);
	double u = fabs(s) * PLENUM_PROFILE_PER_RC;
	return u * plenum_profile_at_((const double (*)[4])cell, u);
}
