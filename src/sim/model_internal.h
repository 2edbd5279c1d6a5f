/* src/sim/model_internal.h: the model's layout, private to the library, and the
 * one definition of the acceleration that every integration path shares
 * (the scalar reference over all holes and the per-cell candidate lists give
 * bit-identical sums because both add the acting holes in canonical order,
 * and the batched lanes of lanes.c repeat plenum_model_push_'s operations). */
#ifndef PLENUM_MODEL_INTERNAL_H
#define PLENUM_MODEL_INTERNAL_H

#include <math.h>
#include <stdint.h>
#include "plenum/model.h"

/* Doubles in a hole's record (rec, crec): hx, hy, ha (the physical
 * model's: ha times pinv, the push per metre of offset over psi) and 0. */
#define PLENUM_REC 4

/* The computed profile of the jet's push (profile.c): its offsets, and
 * the cells of 1 / PLENUM_PROFILE_PER_RC r_cone that carry its cubic out
 * to its last offset, 1.30 r_cone. */
#define PLENUM_PROFILE_KNOTS 13
#define PLENUM_PROFILE_PER_RC 100.0
#define PLENUM_PROFILE_CELLS 130

/* The profile's cells at plenum pressure dp over norm: cell[c][0..3] the
 * cubic in the cell's own t in [0, 1) of psi = phi / u, phi the profile and
 * u = c + t the offset in cells; tail[c] the integral of phi over the cells
 * from c on, in cell widths (tail[PLENUM_PROFILE_CELLS] = 0). */
void plenum_profile_build_(double dp, double norm, double (*cell)[4], double *tail);

/* psi at u cells from the axis, 0 outside the profile's cells; the push
 * along (dx, dy) is its strength times psi times the cells per metre.  The
 * lanes of lanes.c repeat these operations. */
static inline double plenum_profile_at_(const double (*cell)[4], double u)
{
	if (!(u < PLENUM_PROFILE_CELLS))
		return 0.0;
	int k = (int)u;
	double t = u - (double)k;
	const double *c = cell[k];
	/* Estrin's order: two short chains rather than Horner's one long. */
	return (c[0] + t * c[1]) + (t * t) * (c[2] + t * c[3]);
}

/* The integral over t from 0 to t1 of phi = (c + t) psi(t) in the cell e
 * (psi's cubic) at index c. */
static inline double plenum_profile_integral_(const double *e, int c, double t1)
{
	double k = c;
	double a0 = k * e[0], a1 = k * e[1] + e[0], a2 = k * e[2] + e[1], a3 = k * e[3] + e[2];
	double a4 = e[3];
	return t1 * (a0 + t1 * (a1 / 2.0 + t1 * (a2 / 3.0 + t1 * (a3 / 4.0 + t1 * a4 / 5.0))));
}

/* A cell's list holds every hole whose cone comes within this many cells of
 * the cell, so that it serves any point that near. */
#define PLENUM_GRID_NEAR 0.5

struct plenum_model {
	plenum_model_kind kind;
	double w2;       /* 1/s^2, k / m: stiffness over effective mass */
	double gamma;    /* 1/s, damping rate omega / Q, 0 for none */
	double mass;     /* kg, the effective mass at the tip */
	double rc, rc2;  /* m, m^2: cone radius and its square */
	/* The finite jets of the physical and driven models (docs/driven.md):
	 * the widest one's support (rc plus its rim's half-width) squared;
	 * per hole, the inverse width of the jet's fade at the apex, where the
	 * rim's fade starts and its inverse width (the driven model's drag), and
	 * (a hair beyond) the push's support squared.  For the
	 * driven model's lean, the cone's half-angle, 1 / L and 1 / sin(2 a).
	 * For the paper model sup2 is rc2 and the arrays are NULL. */
	double sup2, half_angle, inv_len, inv_sin2a;
	double *apex_inv, *rim0, *rim_inv, *hsup2;
	/* The physical and driven models' push across the offset: the
	 * computed profile's cells at this model's pressure (32-byte aligned),
	 * their tails' integrals, and cells per metre. */
	double (*prof)[4];
	double *ptail;
	double pinv;
	/* The driven model's jets' drag on the moving cone (docs/driven.md):
	 * cot(a) over the jet's speed at the hole (s/m, 0 with the air off),
	 * cot(a) and the apex's gap for the height where a jet meets the cone,
	 * and per hole the entrainment's growth of the jet's mass flux per
	 * metre of height, 0.32 / d_e (d_e the jet's diameter at the vena
	 * contracta). */
	double drag_coef, cot_a, *entrain;
	double pressure; /* Pa absolute, the plenum pressure the jets see */
	double wells;    /* J, sum of F_i r_cone (bounds the paper model's wells) */
	size_t n;
	/* Holes in canonical order; index n is a sentinel far away that never
	 * acts (padding for batched lanes). */
	double *hx, *hy; /* m */
	double *ha;      /* m/s^2, signed: +F/m pushes away, -F/m pulls (paper) */
	double *hf;      /* N, F_i */
	double *hd;      /* m, diameter */
	int *id;
	uint64_t *key;   /* a random 64-bit key per hole; membership signatures sum them */
	/* The same holes as records, for loading one per SIMD lane: hx, hy, ha
	 * and 0; 32-byte aligned, n + 1 of them. */
	double (*rec)[PLENUM_REC];
	/* A uniform grid over the cones' bounding box; cell c lists (ascending)
	 * the holes whose cone disc reaches into it.  Points off the grid lie in
	 * no cone. */
	double gx0, gy0; /* m, lower-left corner */
	double ginv;     /* 1/m, cells per metre */
	double gnear2;   /* m^2, (PLENUM_GRID_NEAR cells)^2: a list serves points this near its cell */
	int gnx, gny;
	uint32_t *cstart; /* gnx*gny + 1 offsets into clist */
	uint32_t *clist;
	/* The records of clist's holes in clist's order (crec[k] is
	 * rec[clist[k]]), so that a cell's candidates load without the
	 * indirection; 32-byte aligned. */
	double (*crec)[PLENUM_REC];
};

/* The candidate list of the cell holding (x, y): *count holes from the
 * returned array, or none when the point is off the grid. */
static inline const uint32_t *plenum_model_cell(const plenum_model *m, double x, double y,
                                                 uint32_t *count)
{
	double fx = (x - m->gx0) * m->ginv;
	double fy = (y - m->gy0) * m->ginv;
	/* The comparisons are false for NaN, so a broken state finds no cell. */
	if (!(fx >= 0.0 && fy >= 0.0 && fx < (double)m->gnx && fy < (double)m->gny)) {
		*count = 0;
		return NULL;
	}
	size_t c = (size_t)fy * (size_t)m->gnx + (size_t)fx;
	*count = m->cstart[c + 1] - m->cstart[c];
	return m->clist + m->cstart[c];
}

/* The driven jet's shares at distance rho from hole j (docs/driven.md):
 * *apex, near the apex, where the jet meets both sides of the cone and the
 * net push grows from 0 as the far side's share shrinks; and the return
 * value, the share the cone catches across its rim. */
static inline double plenum_model_driven_shares_(const plenum_model *m, size_t j, double rho,
                                                 double *apex)
{
	double t = rho * m->apex_inv[j];
	*apex = t < 1.0 ? t * (2.0 - t) : 1.0;
	double u = (rho - m->rim0[j]) * m->rim_inv[j];
	return u > 0.0 ? (u >= 1.0 ? 0.0 : 1.0 - u * u * (3.0 - 2.0 * u)) : 1.0;
}

/* The driven model's push of hole j at (x, y), added to (*sx, *sy), and the
 * drag of its jet on the moving cone, added to the symmetric rate matrix
 * g (1/s: xx, xy, yy; the acceleration is -g v); returns whether the tip
 * lies under its cone (for the membership signature).  docs/driven.md
 * derives each factor. */
static inline int plenum_model_jet_driven_(const plenum_model *m, size_t j, double x, double y,
                                           double *sx, double *sy, double g[3])
{
	double dx = x - m->hx[j], dy = y - m->hy[j];
	double d2 = dx * dx + dy * dy;
	if (!(d2 < m->sup2))
		return d2 < m->rc2;
	double rho = sqrt(d2), q;
	double rim = plenum_model_driven_shares_(m, j, rho, &q);
	/* The jet's drag: the mass flux the cone catches, grown by entrainment
	 * up to the height where the jet meets the cone, times cos^2 a, acts
	 * on the velocity along the line to the hole; where the jet straddles
	 * the apex, on every direction alike. */
	double z = PLENUM_CONE_GAP + fmin(rho, m->rc) * m->cot_a;
	double gj = m->ha[j] * m->drag_coef * fmax(1.0, m->entrain[j] * z) * rim;
	if (d2 > 0.0) {
		double c = gj * q / d2, iso = 0.5 * gj * (1.0 - q);
		g[0] += c * dx * dx + iso;
		g[1] += c * dx * dy;
		g[2] += c * dy * dy + iso;
	} else {
		g[0] += 0.5 * gj;
		g[2] += 0.5 * gj;
		return 1;
	}
	/* The push: the computed profile (profile.c), as the physical model's. */
	double u = rho * m->pinv;
	double s = u * plenum_profile_at_((const double (*)[4])m->prof, u);
	/* The cone leans with the rod: the side facing the hole, toward -d,
	 * meets the vertical jet at a - (that direction . r) / L. */
	double lean = -(dx * x + dy * y) / rho * m->inv_len;
	double f = m->ha[j] * s * sin(2.0 * (m->half_angle - lean)) * m->inv_sin2a / rho;
	*sx += f * dx;
	*sy += f * dy;
	return d2 < m->rc2;
}

/* Hole j's part of the physical model's acceleration at (x, y): when the
 * tip lies within its jet's support, its push, ha times the computed
 * profile (profile.c) along the line from the hole, ha pinv psi(u) (dx, dy)
 * with ha pinv its record's third entry, is added to (*sx, *sy)
 * and its key to *s.  Inlined into both loops below, so that they add in
 * the same order (bit-identical); the lanes of lanes.c repeat these
 * operations in this order. */
static inline void plenum_model_push_(const plenum_model *m, size_t j, double x, double y,
                                      double *sx, double *sy, uint64_t *s)
{
	double dx = x - m->hx[j];
	double dy = y - m->hy[j];
	double d2 = dx * dx + dy * dy;
	/* hsup2 a hair beyond the support: the test that decides is the
	 * profile's u < PLENUM_PROFILE_CELLS, as the lanes make it. */
	if (!(d2 < m->hsup2[j]))
		return;
	double rho = sqrt(d2);
	double u = rho * m->pinv;
	if (!(u < PLENUM_PROFILE_CELLS))
		return;
	*s += m->key[j];
	if (d2 > 0.0) {
		double f = m->rec[j][2] * plenum_profile_at_((const double (*)[4])m->prof, u);
		*sx += f * dx;
		*sy += f * dy;
	}
}

/* Hole j's part of the paper model's acceleration: its program's force of
 * the full magnitude toward the hole inside the cone radius, nothing
 * outside (DESIGN.md, defect 1).  *mn keeps the least squared distance. */
static inline void plenum_model_jet_(const plenum_model *m, size_t j, double x, double y,
                                     double *sx, double *sy, uint64_t *s, double *mn)
{
	double dx = x - m->hx[j];
	double dy = y - m->hy[j];
	double d2 = dx * dx + dy * dy;
	if (d2 < m->rc2) {
		*s += m->key[j];
		*mn = d2 < *mn ? d2 : *mn;
		if (d2 > 0.0) {
			double f = m->ha[j] / sqrt(d2);
			*sx += f * dx;
			*sy += f * dy;
		}
	}
}

/* Hole j's part of whichever of the physical and paper models m is. */
static inline void plenum_model_term_(const plenum_model *m, size_t j, double x, double y,
                                      double *sx, double *sy, uint64_t *s, double *mn)
{
	if (m->kind == PLENUM_MODEL_PAPER)
		plenum_model_jet_(m, j, x, y, sx, sy, s, mn);
	else
		plenum_model_push_(m, j, x, y, sx, sy, s);
}

/* Contribution of hole j at (x, y) for the physical or the paper model;
 * returns whether it acts (within its support; the paper's: the cone
 * radius).  At the centre the force is 0. */
static inline int plenum_model_jet(const plenum_model *m, size_t j, double x, double y,
                                   double *fx, double *fy)
{
	double sx = 0.0, sy = 0.0, mn = m->rc2;
	uint64_t s = 0;
	plenum_model_term_(m, j, x, y, &sx, &sy, &s, &mn);
	*fx = sx;
	*fy = sy;
	return s != 0;
}

/* The position-dependent acceleration and the membership signature (the sum
 * of the keys of the holes whose cone covers the point) through every hole:
 * the plain scalar reference. */
static inline void plenum_model_accel_all(const plenum_model *m, double x, double y,
                                          double *ax, double *ay, uint64_t *sig, double *md2)
{
	double sx = 0.0, sy = 0.0, mn = m->rc2;
	uint64_t s = 0;
	for (size_t j = 0; j < m->n; j++)
		plenum_model_term_(m, j, x, y, &sx, &sy, &s, &mn);
	*ax = sx - m->w2 * x;
	*ay = sy - m->w2 * y;
	*sig = s;
	*md2 = mn;
}

/* The same through the cell's candidate list: bit-identical results.  *md2
 * gets the least squared distance to the centre of an acting hole (rc2 if
 * none), which tells when the tip nears a cone's apex. */
static inline void plenum_model_accel_grid(const plenum_model *m, double x, double y,
                                           double *ax, double *ay, uint64_t *sig, double *md2)
{
	uint32_t cnt;
	const uint32_t *list = plenum_model_cell(m, x, y, &cnt);
	double sx = 0.0, sy = 0.0, mn = m->rc2;
	uint64_t s = 0;
	for (uint32_t i = 0; i < cnt; i++)
		plenum_model_term_(m, list[i], x, y, &sx, &sy, &s, &mn);
	*ax = sx - m->w2 * x;
	*ay = sy - m->w2 * y;
	*sig = s;
	*md2 = mn;
}

/* The driven model's acceleration through the cell's candidate list, and
 * its jets' drag g (as plenum_model_jet_driven_); *md2 is rc2 (its steps
 * are never split). */
static inline void plenum_model_accel_driven_(const plenum_model *m, double x, double y,
                                              double *ax, double *ay, uint64_t *sig, double *md2,
                                              double g[3])
{
	uint32_t cnt;
	const uint32_t *list = plenum_model_cell(m, x, y, &cnt);
	double sx = 0.0, sy = 0.0;
	uint64_t s = 0;
	g[0] = g[1] = g[2] = 0.0;
	for (uint32_t i = 0; i < cnt; i++)
		s += plenum_model_jet_driven_(m, list[i], x, y, &sx, &sy, g) ? m->key[list[i]] : 0u;
	*ax = sx - m->w2 * x;
	*ay = sy - m->w2 * y;
	*sig = s;
	*md2 = m->rc2;
}

/* The acceleration of whichever model m is, and for the driven model its
 * jets' drag g (the other models have none and leave g as it is), for the
 * integrators that serve more than one; the physical model's own hot paths
 * call plenum_model_accel_grid and plenum_model_accel_all directly. */
static inline void plenum_model_accel_point_(const plenum_model *m, double x, double y,
                                             double *ax, double *ay, uint64_t *sig, double *md2,
                                             double g[3])
{
	if (m->kind == PLENUM_MODEL_DRIVEN)
		plenum_model_accel_driven_(m, x, y, ax, ay, sig, md2, g);
	else
		plenum_model_accel_grid(m, x, y, ax, ay, sig, md2);
}

#endif
