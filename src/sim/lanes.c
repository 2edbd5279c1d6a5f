/* src/sim/lanes.c: eight trajectories stepped together, a schedule's
 * chunk at a time: in two groups of four SIMD lanes (AVX2 where the
 * processor has it) through the per-cell candidate lists, or for reference
 * through the plain scalar loop over all holes.  Every lane does the
 * scalar step's operations in the scalar step's order; a step that crosses
 * one cone boundary away from any apex is located in the lanes with the
 * scalar resolver's operations, and any other step that crosses a boundary
 * or nears an apex is redone by the resolver itself, so all paths give
 * bit-identical trajectories. */
#include <math.h>
#include <pthread.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include "sim/lanes_internal.h"
#include "sim/sim_internal.h"
#include "plenum/common.h"
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define HAVE_AVX2_PATH 1
#endif

#define LANES 4                   /* one AVX2 vector of doubles */
#define ALL_LANES PLENUM_LANES    /* two groups */
_Static_assert(PLENUM_LANES == 2 * LANES, "the lanes are two AVX2 groups");

/* n plain steps of every lane, one lane after another. */
static void steps_scalar(plenum_state *st, const plenum_model *m, double h, long long n,
                         int all, int *acted)
{
	for (int l = 0; l < ALL_LANES; l++) {
		plenum_state s = st[l];
		int a = acted[l];
		for (long long k = 0; k < n; k++) {
			plenum_verlet_step_(&s, m, h, all);
			a |= s.sig != 0;
		}
		st[l] = s;
		acted[l] = a;
	}
}

#ifdef HAVE_AVX2_PATH
typedef struct {
	__m256d x, y, vx, vy, ax, ay, md2;
	__m256i sig, act;
} vgroup;

/* Every lane's copy of the constants of a step of length step. */
typedef struct {
	__m256d h, hh, h2, w2, rc2, zero, half, one, two, twohalf, sign;
	__m256d gx0, gy0, ginv, nx1, ny1, near2; /* the grid */
	__m256d z2h2, afh4, zone, afloor;        /* the apex zone */
	__m256d tol;                             /* the crossing locator's */
	__m256i izero, ones, ione, lanebit;
	__m128i gnx; /* cells per grid row, in each 32-bit lane */
	double step;
} vconst;

/* Four rows of four doubles transposed: r[k] gets element k of each row. */
__attribute__((target("avx2"), always_inline)) static inline void transpose4(__m256d q0, __m256d q1,
                                                                             __m256d q2, __m256d q3,
                                                                             __m256d r[4])
{
	__m256d t0 = _mm256_unpacklo_pd(q0, q1), t1 = _mm256_unpackhi_pd(q0, q1);
	__m256d t2 = _mm256_unpacklo_pd(q2, q3), t3 = _mm256_unpackhi_pd(q2, q3);
	r[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
	r[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
	r[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
	r[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}

/* The four states' (x, y, vx, vy) and (ax, ay, sig, md2) lie consecutive
 * in plenum_state: each is one load per lane, then a transpose. */
_Static_assert(offsetof(plenum_state, vy) == offsetof(plenum_state, x) + 3 * sizeof(double) &&
                   offsetof(plenum_state, md2) == offsetof(plenum_state, ax) + 3 * sizeof(double),
               "plenum_state's fields in the order the lanes load them");
__attribute__((target("avx2"), always_inline)) static inline void vload(vgroup *g, const plenum_state *st,
                                                         const int *acted)
{
	__m256d r[4];
	transpose4(_mm256_loadu_pd(&st[0].x), _mm256_loadu_pd(&st[1].x), _mm256_loadu_pd(&st[2].x),
	           _mm256_loadu_pd(&st[3].x), r);
	g->x = r[0];
	g->y = r[1];
	g->vx = r[2];
	g->vy = r[3];
	transpose4(_mm256_loadu_pd(&st[0].ax), _mm256_loadu_pd(&st[1].ax), _mm256_loadu_pd(&st[2].ax),
	           _mm256_loadu_pd(&st[3].ax), r);
	g->ax = r[0];
	g->ay = r[1];
	g->sig = _mm256_castpd_si256(r[2]);
	g->md2 = r[3];
	g->act = _mm256_set_epi64x(acted[3] ? -1 : 0, acted[2] ? -1 : 0, acted[1] ? -1 : 0,
	                           acted[0] ? -1 : 0);
}

__attribute__((target("avx2"), always_inline)) static inline void vstore(const vgroup *g, plenum_state *st,
                                                          int *acted)
{
	__m256d r[4];
	transpose4(g->x, g->y, g->vx, g->vy, r);
	for (int l = 0; l < LANES; l++)
		_mm256_storeu_pd(&st[l].x, r[l]);
	transpose4(g->ax, g->ay, _mm256_castsi256_pd(g->sig), g->md2, r);
	for (int l = 0; l < LANES; l++)
		_mm256_storeu_pd(&st[l].ax, r[l]);
	long long oa[LANES];
	_mm256_storeu_si256((__m256i *)oa, g->act);
	for (int l = 0; l < LANES; l++)
		acted[l] = oa[l] != 0;
}

/* The candidate lists of the cells holding the four points (X, Y), as
 * plenum_model_cell finds them: their records in list, their counts
 * returned, the longest in *maxc. */
__attribute__((target("avx2"), always_inline)) static inline __m256i
vcells(const vconst *c, const plenum_model *m, __m256d X, __m256d Y, const double *list[LANES],
       uint32_t *maxc)
{
	__m256d FX = _mm256_mul_pd(_mm256_sub_pd(X, c->gx0), c->ginv);
	__m256d FY = _mm256_mul_pd(_mm256_sub_pd(Y, c->gy0), c->ginv);
	/* Clamped onto the grid, whose outermost cells list no hole: a point
	 * off the grid finds no candidates, as plenum_model_cell says, and NaN
	 * (which max turns into its second operand) lands in cell 0.  On the
	 * grid the truncations are the index's. */
	FX = _mm256_min_pd(_mm256_max_pd(FX, c->zero), c->nx1);
	FY = _mm256_min_pd(_mm256_max_pd(FY, c->zero), c->ny1);
	__m128i CELL = _mm_add_epi32(_mm_mullo_epi32(_mm256_cvttpd_epi32(FY), c->gnx),
	                             _mm256_cvttpd_epi32(FX));
	/* Unrolled and kept in registers: counts stored to memory and loaded
	 * back as one vector would wait for the stores. */
	uint32_t e0 = (uint32_t)_mm_cvtsi128_si32(CELL), e1 = (uint32_t)_mm_extract_epi32(CELL, 1);
	uint32_t e2 = (uint32_t)_mm_extract_epi32(CELL, 2), e3 = (uint32_t)_mm_extract_epi32(CELL, 3);
	/* A cell's start and the next cell's, in one (little-endian) load. */
	uint64_t b0, b1, b2, b3;
	memcpy(&b0, m->cstart + e0, sizeof b0);
	memcpy(&b1, m->cstart + e1, sizeof b1);
	memcpy(&b2, m->cstart + e2, sizeof b2);
	memcpy(&b3, m->cstart + e3, sizeof b3);
	uint32_t k0 = (uint32_t)b0, k1 = (uint32_t)b1, k2 = (uint32_t)b2, k3 = (uint32_t)b3;
	uint32_t n0 = (uint32_t)(b0 >> 32) - k0, n1 = (uint32_t)(b1 >> 32) - k1;
	uint32_t n2 = (uint32_t)(b2 >> 32) - k2, n3 = (uint32_t)(b3 >> 32) - k3;
	list[0] = m->crec[k0];
	list[1] = m->crec[k1];
	list[2] = m->crec[k2];
	list[3] = m->crec[k3];
	uint32_t m01 = n0 > n1 ? n0 : n1, m23 = n2 > n3 ? n2 : n3;
	*maxc = m01 > m23 ? m01 : m23;
	__m128i C32 = _mm_cvtsi32_si128((int)n0);
	C32 = _mm_insert_epi32(C32, (int)n1, 1);
	C32 = _mm_insert_epi32(C32, (int)n2, 2);
	C32 = _mm_insert_epi32(C32, (int)n3, 3);
	return _mm256_cvtepu32_epi64(C32);
}

/* Candidate i of each lane's list: the four records (hx, hy, ha, key)
 * transposed into four vectors. */
__attribute__((target("avx2"), always_inline)) static inline void
vrecords(const double *const list[LANES], uint32_t i, __m256d *HX, __m256d *HY, __m256d *HA,
         __m256i *KEY)
{
	__m256d q0 = _mm256_load_pd(list[0] + 4 * (size_t)i);
	__m256d q1 = _mm256_load_pd(list[1] + 4 * (size_t)i);
	__m256d q2 = _mm256_load_pd(list[2] + 4 * (size_t)i);
	__m256d q3 = _mm256_load_pd(list[3] + 4 * (size_t)i);
	__m256d t0 = _mm256_unpacklo_pd(q0, q1), t1 = _mm256_unpackhi_pd(q0, q1);
	__m256d t2 = _mm256_unpacklo_pd(q2, q3), t3 = _mm256_unpackhi_pd(q2, q3);
	*HX = _mm256_permute2f128_pd(t0, t2, 0x20);
	*HY = _mm256_permute2f128_pd(t1, t3, 0x20);
	*HA = _mm256_permute2f128_pd(t0, t2, 0x31);
	*KEY = _mm256_castpd_si256(_mm256_permute2f128_pd(t1, t3, 0x31));
}

/* A group's step in progress: the half-step velocity, the end, its
 * candidates and the sums over them so far. */
typedef struct {
	__m256d VHX, VHY, X1, Y1, SX, SY, MD2;
	__m256i SIG1, CNT;
	const double *list[LANES];
	uint32_t maxc;
	int atstart; /* the lists are those of the step's start */
} vwork;

/* A step's candidate lists, handed on by value. */
typedef struct {
	const double *list[LANES];
	uint32_t maxc;
	int atstart;
} vlists;

/* The sums over the candidates, empty: no force, no cone, no distance. */
__attribute__((target("avx2"), always_inline)) static inline void vsums_start(vwork *w,
                                                                              const vconst *c)
{
	w->SX = c->zero;
	w->SY = c->zero;
	w->MD2 = c->rc2;
	w->SIG1 = c->izero;
}

/* A step's start: the drift, and the candidates looked up at the start so
 * that the lookup does not wait for the step's end: a list serves points
 * near its cell (PLENUM_GRID_NEAR, see build_grid), and the step moves the
 * lanes less than that, which is checked.  A faster lane looks up at the
 * end. */
__attribute__((target("avx2"), always_inline)) static inline void
vbegin(const vgroup *g, const vconst *c, const plenum_model *m, vwork *w)
{
	w->VHX = _mm256_add_pd(g->vx, _mm256_mul_pd(c->hh, g->ax));
	w->VHY = _mm256_add_pd(g->vy, _mm256_mul_pd(c->hh, g->ay));
	w->X1 = _mm256_add_pd(g->x, _mm256_mul_pd(c->h, w->VHX));
	w->Y1 = _mm256_add_pd(g->y, _mm256_mul_pd(c->h, w->VHY));
	w->CNT = vcells(c, m, g->x, g->y, w->list, &w->maxc);
	w->atstart = 1;
	__m256d MOVE2 = _mm256_mul_pd(c->h2, _mm256_add_pd(_mm256_mul_pd(w->VHX, w->VHX),
	                                                   _mm256_mul_pd(w->VHY, w->VHY)));
	if (_mm256_movemask_pd(_mm256_cmp_pd(MOVE2, c->near2, _CMP_NLT_UQ))) {
		w->CNT = vcells(c, m, w->X1, w->Y1, w->list, &w->maxc);
		w->atstart = 0;
	}
	vsums_start(w, c);
}

/* Candidate i of every lane, the trips taken in order from 0: the scalar
 * sum's next term.  w->CNT counts down the candidates each lane has left. */
__attribute__((target("avx2"), always_inline)) static inline void vtrip(vwork *w, const vconst *c,
                                                                        uint32_t i)
{
	__m256d HX, HY, HA;
	__m256i KEY;
	vrecords(w->list, i, &HX, &HY, &HA, &KEY);
	__m256d DX = _mm256_sub_pd(w->X1, HX), DY = _mm256_sub_pd(w->Y1, HY);
	__m256d D2 = _mm256_add_pd(_mm256_mul_pd(DX, DX), _mm256_mul_pd(DY, DY));
	/* A lane past its own list reads another cell's record: not its. */
	__m256d IN = _mm256_and_pd(_mm256_cmp_pd(D2, c->rc2, _CMP_LT_OQ),
	                           _mm256_castsi256_pd(_mm256_cmpgt_epi64(w->CNT, c->izero)));
	w->CNT = _mm256_sub_epi64(w->CNT, c->ione);
	/* No test for a trip with no lane inside: its square root and division
	 * cost less than the branch mispredicted. */
	w->SIG1 = _mm256_add_epi64(w->SIG1, _mm256_and_si256(KEY, _mm256_castpd_si256(IN)));
	w->MD2 = _mm256_blendv_pd(w->MD2, _mm256_min_pd(D2, w->MD2), IN);
	__m256d POS = _mm256_and_pd(IN, _mm256_cmp_pd(D2, c->zero, _CMP_GT_OQ));
	__m256d F = _mm256_div_pd(HA, _mm256_sqrt_pd(D2));
	w->SX = _mm256_add_pd(w->SX, _mm256_and_pd(_mm256_mul_pd(F, DX), POS));
	w->SY = _mm256_add_pd(w->SY, _mm256_and_pd(_mm256_mul_pd(F, DY), POS));
}

/* The acceleration, membership signature and least squared distance at the
 * four points (PX, PY) through the lists list (counts CNT, the longest
 * maxc), which must serve the points. */
__attribute__((target("avx2"), always_inline)) static inline void
vaccel_lists(const vconst *c, __m256d PX, __m256d PY, const double *const list[LANES],
             __m256i CNT, uint32_t maxc, __m256d *AX, __m256d *AY, __m256i *SIG, __m256d *MD2)
{
	vwork w;
	w.X1 = PX;
	w.Y1 = PY;
	w.CNT = CNT;
	for (int l = 0; l < LANES; l++)
		w.list[l] = list[l];
	vsums_start(&w, c);
	for (uint32_t i = 0; i < maxc; i++)
		vtrip(&w, c, i);
	*AX = _mm256_sub_pd(w.SX, _mm256_mul_pd(c->w2, PX));
	*AY = _mm256_sub_pd(w.SY, _mm256_mul_pd(c->w2, PY));
	*SIG = w.SIG1;
	*MD2 = w.MD2;
}

/* The same as plenum_model_accel_grid finds them, through the points' own
 * cells. */
__attribute__((target("avx2"), always_inline)) static inline void
vaccel(const vconst *c, const plenum_model *m, __m256d PX, __m256d PY, __m256d *AX, __m256d *AY,
       __m256i *SIG, __m256d *MD2)
{
	const double *list[LANES];
	uint32_t maxc;
	__m256i CNT = vcells(c, m, PX, PY, list, &maxc);
	vaccel_lists(c, PX, PY, list, CNT, maxc, AX, AY, SIG, MD2);
}

/* g(T) and its derivative *D for the crossing holes (HX, HY), as the
 * resolver's boundary() computes them. */
__attribute__((target("avx2"), always_inline)) static inline __m256d
vboundary(const vconst *c, const vgroup *g, __m256d HX, __m256d HY, __m256d T, __m256d *D)
{
	__m256d HT = _mm256_mul_pd(c->half, T);
	__m256d GX = _mm256_sub_pd(
		_mm256_add_pd(g->x, _mm256_mul_pd(T, _mm256_add_pd(g->vx, _mm256_mul_pd(HT, g->ax)))), HX);
	__m256d GY = _mm256_sub_pd(
		_mm256_add_pd(g->y, _mm256_mul_pd(T, _mm256_add_pd(g->vy, _mm256_mul_pd(HT, g->ay)))), HY);
	__m256d UX = _mm256_add_pd(g->vx, _mm256_mul_pd(T, g->ax));
	__m256d UY = _mm256_add_pd(g->vy, _mm256_mul_pd(T, g->ay));
	*D = _mm256_mul_pd(c->two, _mm256_add_pd(_mm256_mul_pd(GX, UX), _mm256_mul_pd(GY, UY)));
	return _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(GX, GX), _mm256_mul_pd(GY, GY)), c->rc2);
}

/* Moves the bracket's end on T's side to T, in the lanes of mask U. */
__attribute__((target("avx2"), always_inline)) static inline void
vbracket(__m256d U, __m256d G, __m256d T, __m256d IN0, __m256d zero, __m256d *LO, __m256d *GLO,
         __m256d *HI, __m256d *GHI)
{
	/* (g < 0) == in0: T lies on the start's side. */
	__m256d NEARSIDE = _mm256_xor_pd(_mm256_cmp_pd(G, zero, _CMP_LT_OQ), IN0);
	NEARSIDE = _mm256_andnot_pd(NEARSIDE, U);
	__m256d FARSIDE = _mm256_andnot_pd(NEARSIDE, U);
	*LO = _mm256_blendv_pd(*LO, T, NEARSIDE);
	*GLO = _mm256_blendv_pd(*GLO, G, NEARSIDE);
	*HI = _mm256_blendv_pd(*HI, T, FARSIDE);
	*GHI = _mm256_blendv_pd(*GHI, G, FARSIDE);
}

/* The lanes of lanes (a bit mask), which crossed a cone boundary away
 * from any apex, in the common case: one hole's boundary crossed, away from any apex, nothing
 * more to locate in the rest of the step.  Every lane does the resolver's
 * operations in the resolver's order (src/sim.c: piece, crossing_time), so
 * the states are the resolver's own; a lane off the common case is left to
 * the resolver.  n holds the plain step's end.  Returns the lanes done. */
__attribute__((target("avx2"), always_inline)) static inline int
vcross(vgroup *g, const vgroup *n, vlists L, __m256i CNT, int lanes, const vconst *c,
       const plenum_model *m)
{
	__m256d ACT = _mm256_castsi256_pd(_mm256_cmpgt_epi64(
		_mm256_and_si256(_mm256_set1_epi64x(lanes), c->lanebit), c->izero));
	/* The resolver takes the start's cell list when the end is near enough
	 * for it. */
	__m256d MX = _mm256_sub_pd(n->x, g->x), MY = _mm256_sub_pd(n->y, g->y);
	ACT = _mm256_and_pd(ACT, _mm256_cmp_pd(_mm256_add_pd(_mm256_mul_pd(MX, MX), _mm256_mul_pd(MY, MY)),
	                                       c->near2, _CMP_LT_OQ));
	if (!_mm256_movemask_pd(ACT))
		return 0;
	/* The start's lists, as the step looked them up. */
	const double *list[LANES];
	uint32_t maxc = L.maxc;
	for (int l = 0; l < LANES; l++)
		list[l] = L.list[l];
	if (!L.atstart)
		CNT = vcells(c, m, g->x, g->y, list, &maxc);
	/* The candidates whose cover differs between the ends: exactly one. */
	__m256d JHX = c->zero, JHY = c->zero, JG0 = c->one, JG1 = c->one, IN0 = c->zero;
	__m256i NCH = c->izero;
	for (uint32_t i = 0; i < maxc; i++) {
		__m256d HX, HY, HA;
		__m256i KEY;
		vrecords(list, i, &HX, &HY, &HA, &KEY);
		__m256d AX0 = _mm256_sub_pd(g->x, HX), AY0 = _mm256_sub_pd(g->y, HY);
		__m256d BX1 = _mm256_sub_pd(n->x, HX), BY1 = _mm256_sub_pd(n->y, HY);
		__m256d G0 = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(AX0, AX0), _mm256_mul_pd(AY0, AY0)),
		                           c->rc2);
		__m256d G1 = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(BX1, BX1), _mm256_mul_pd(BY1, BY1)),
		                           c->rc2);
		__m256d I0 = _mm256_cmp_pd(G0, c->zero, _CMP_LT_OQ);
		__m256d CH = _mm256_xor_pd(I0, _mm256_cmp_pd(G1, c->zero, _CMP_LT_OQ));
		CH = _mm256_and_pd(CH, _mm256_castsi256_pd(_mm256_cmpgt_epi64(
		                           CNT, _mm256_set1_epi64x((long long)i))));
		NCH = _mm256_sub_epi64(NCH, _mm256_castpd_si256(CH));
		JHX = _mm256_blendv_pd(JHX, HX, CH);
		JHY = _mm256_blendv_pd(JHY, HY, CH);
		JG0 = _mm256_blendv_pd(JG0, G0, CH);
		JG1 = _mm256_blendv_pd(JG1, G1, CH);
		IN0 = _mm256_blendv_pd(IN0, I0, CH);
	}
	ACT = _mm256_and_pd(ACT, _mm256_castsi256_pd(_mm256_cmpeq_epi64(NCH, c->ione)));
	if (!_mm256_movemask_pd(ACT))
		return 0;
	/* crossing_time: the secant start, Newton's method in the bracket, a
	 * probe either side. */
	__m256d H = c->h, TOL = c->tol, D;
	__m256d LO = c->zero, HI = H, GLO = JG0, GHI = JG1;
	__m256d T = _mm256_div_pd(_mm256_sub_pd(_mm256_mul_pd(LO, GHI), _mm256_mul_pd(HI, GLO)),
	                          _mm256_sub_pd(GHI, GLO));
	__m256d MID = _mm256_mul_pd(c->half, _mm256_add_pd(LO, HI));
	__m256d INSIDE = _mm256_and_pd(_mm256_cmp_pd(T, LO, _CMP_GT_OQ), _mm256_cmp_pd(T, HI, _CMP_LT_OQ));
	T = _mm256_blendv_pd(MID, T, INSIDE);
	__m256d RUN = ACT;
	for (int it = 0; it < 8 && _mm256_movemask_pd(RUN); it++) {
		__m256d G = vboundary(c, g, JHX, JHY, T, &D);
		vbracket(RUN, G, T, IN0, c->zero, &LO, &GLO, &HI, &GHI);
		RUN = _mm256_andnot_pd(_mm256_cmp_pd(G, c->zero, _CMP_EQ_OQ), RUN);
		MID = _mm256_mul_pd(c->half, _mm256_add_pd(LO, HI));
		__m256d NEXT = _mm256_blendv_pd(MID, _mm256_sub_pd(T, _mm256_div_pd(G, D)),
		                                _mm256_cmp_pd(D, c->zero, _CMP_NEQ_UQ));
		INSIDE = _mm256_and_pd(_mm256_cmp_pd(NEXT, LO, _CMP_GT_OQ),
		                       _mm256_cmp_pd(NEXT, HI, _CMP_LT_OQ));
		NEXT = _mm256_blendv_pd(MID, NEXT, INSIDE);
		__m256d STEP = _mm256_andnot_pd(c->sign, _mm256_sub_pd(NEXT, T));
		T = _mm256_blendv_pd(T, NEXT, RUN);
		RUN = _mm256_andnot_pd(_mm256_cmp_pd(STEP, TOL, _CMP_LT_OQ), RUN);
	}
	__m256d P[2] = {_mm256_sub_pd(T, TOL), _mm256_add_pd(T, TOL)};
	for (int k = 0; k < 2; k++) {
		__m256d U = _mm256_and_pd(ACT, _mm256_and_pd(_mm256_cmp_pd(P[k], LO, _CMP_GT_OQ),
		                                             _mm256_cmp_pd(P[k], HI, _CMP_LT_OQ)));
		__m256d G = vboundary(c, g, JHX, JHY, P[k], &D);
		vbracket(U, G, P[k], IN0, c->zero, &LO, &GLO, &HI, &GHI);
	}
	/* A bracket still open takes regula falsi: the resolver's. */
	ACT = _mm256_andnot_pd(
		_mm256_cmp_pd(_mm256_sub_pd(HI, LO), _mm256_mul_pd(c->twohalf, TOL), _CMP_GT_OQ), ACT);
	__m256d SB = HI;
	/* Drift to the crossing; close the kick with the field of the cones that
	 * covered the start. */
	__m256d HB = _mm256_mul_pd(c->half, SB);
	__m256d KX = _mm256_add_pd(g->vx, _mm256_mul_pd(HB, g->ax));
	__m256d KY = _mm256_add_pd(g->vy, _mm256_mul_pd(HB, g->ay));
	__m256d XS = _mm256_add_pd(g->x, _mm256_mul_pd(SB, KX));
	__m256d YS = _mm256_add_pd(g->y, _mm256_mul_pd(SB, KY));
	/* At the crossing, one pass over the start's list gives both the field
	 * of the cones that covered the start and the field there (the list
	 * serves points near the start; one farther looks up its own). */
	__m256d OX = c->zero, OY = c->zero, SX = c->zero, SY = c->zero, GD2 = c->rc2;
	__m256i GSIG = c->izero;
	__m256d SX0 = _mm256_sub_pd(XS, g->x), SY0 = _mm256_sub_pd(YS, g->y);
	int far = _mm256_movemask_pd(_mm256_andnot_pd(
		_mm256_cmp_pd(_mm256_add_pd(_mm256_mul_pd(SX0, SX0), _mm256_mul_pd(SY0, SY0)), c->near2,
		              _CMP_LT_OQ),
		ACT));
	for (uint32_t i = 0; i < maxc; i++) {
		__m256d HX, HY, HA;
		__m256i KEY;
		vrecords(list, i, &HX, &HY, &HA, &KEY);
		__m256d VALID = _mm256_castsi256_pd(
			_mm256_cmpgt_epi64(CNT, _mm256_set1_epi64x((long long)i)));
		__m256d AX0 = _mm256_sub_pd(g->x, HX), AY0 = _mm256_sub_pd(g->y, HY);
		__m256d ON = _mm256_and_pd(
			_mm256_cmp_pd(_mm256_add_pd(_mm256_mul_pd(AX0, AX0), _mm256_mul_pd(AY0, AY0)), c->rc2,
			              _CMP_LT_OQ),
			VALID);
		__m256d DX = _mm256_sub_pd(XS, HX), DY = _mm256_sub_pd(YS, HY);
		__m256d D2 = _mm256_add_pd(_mm256_mul_pd(DX, DX), _mm256_mul_pd(DY, DY));
		__m256d IN = _mm256_and_pd(_mm256_cmp_pd(D2, c->rc2, _CMP_LT_OQ), VALID);
		__m256d POS = _mm256_cmp_pd(D2, c->zero, _CMP_GT_OQ);
		GSIG = _mm256_add_epi64(GSIG, _mm256_and_si256(KEY, _mm256_castpd_si256(IN)));
		GD2 = _mm256_blendv_pd(GD2, _mm256_min_pd(D2, GD2), IN);
		__m256d F = _mm256_div_pd(HA, _mm256_sqrt_pd(D2));
		__m256d FX = _mm256_mul_pd(F, DX), FY = _mm256_mul_pd(F, DY);
		ON = _mm256_and_pd(ON, POS);
		IN = _mm256_and_pd(IN, POS);
		OX = _mm256_add_pd(OX, _mm256_and_pd(FX, ON));
		OY = _mm256_add_pd(OY, _mm256_and_pd(FY, ON));
		SX = _mm256_add_pd(SX, _mm256_and_pd(FX, IN));
		SY = _mm256_add_pd(SY, _mm256_and_pd(FY, IN));
	}
	OX = _mm256_sub_pd(OX, _mm256_mul_pd(c->w2, XS));
	OY = _mm256_sub_pd(OY, _mm256_mul_pd(c->w2, YS));
	__m256d GX = _mm256_sub_pd(SX, _mm256_mul_pd(c->w2, XS));
	__m256d GY = _mm256_sub_pd(SY, _mm256_mul_pd(c->w2, YS));
	if (far)
		vaccel(c, m, XS, YS, &GX, &GY, &GSIG, &GD2);
	/* vx + (sb / 2) ax, the drift's own inner term, then the closing kick. */
	__m256d VXS = _mm256_add_pd(KX, _mm256_mul_pd(HB, OX));
	__m256d VYS = _mm256_add_pd(KY, _mm256_mul_pd(HB, OY));
	/* The rest of the step, which must see no further crossing or apex. */
	__m256d REM = _mm256_sub_pd(H, SB);
	ACT = _mm256_and_pd(ACT, _mm256_cmp_pd(REM, c->zero, _CMP_GT_OQ));
	__m256d HH = _mm256_mul_pd(c->half, REM);
	__m256d VHX = _mm256_add_pd(VXS, _mm256_mul_pd(HH, GX));
	__m256d VHY = _mm256_add_pd(VYS, _mm256_mul_pd(HH, GY));
	__m256d X1 = _mm256_add_pd(XS, _mm256_mul_pd(REM, VHX));
	__m256d Y1 = _mm256_add_pd(YS, _mm256_mul_pd(REM, VHY));
	__m256d A1X, A1Y, MD2;
	__m256i SIG1;
	__m256d EX0 = _mm256_sub_pd(X1, g->x), EY0 = _mm256_sub_pd(Y1, g->y);
	if (_mm256_movemask_pd(_mm256_andnot_pd(
		    _mm256_cmp_pd(_mm256_add_pd(_mm256_mul_pd(EX0, EX0), _mm256_mul_pd(EY0, EY0)),
		                  c->near2, _CMP_LT_OQ),
		    ACT))) {
		vaccel(c, m, X1, Y1, &A1X, &A1Y, &SIG1, &MD2);
	} else {
		vaccel_lists(c, X1, Y1, list, CNT, maxc, &A1X, &A1Y, &SIG1, &MD2);
	}
	__m256d R2 = _mm256_mul_pd(REM, REM);
	__m256d ZONE2 = _mm256_add_pd(
		_mm256_mul_pd(_mm256_mul_pd(c->zone, R2),
		              _mm256_add_pd(_mm256_mul_pd(VHX, VHX), _mm256_mul_pd(VHY, VHY))),
		_mm256_mul_pd(c->afloor, _mm256_mul_pd(R2, R2)));
	ACT = _mm256_andnot_pd(_mm256_or_pd(_mm256_cmp_pd(MD2, ZONE2, _CMP_LT_OQ),
	                                    _mm256_cmp_pd(GD2, ZONE2, _CMP_LT_OQ)),
	                       ACT);
	ACT = _mm256_and_pd(ACT, _mm256_castsi256_pd(_mm256_cmpeq_epi64(SIG1, GSIG)));
	int done = _mm256_movemask_pd(ACT);
	if (!done)
		return 0;
	g->x = _mm256_blendv_pd(g->x, X1, ACT);
	g->y = _mm256_blendv_pd(g->y, Y1, ACT);
	g->vx = _mm256_blendv_pd(g->vx, _mm256_add_pd(VHX, _mm256_mul_pd(HH, A1X)), ACT);
	g->vy = _mm256_blendv_pd(g->vy, _mm256_add_pd(VHY, _mm256_mul_pd(HH, A1Y)), ACT);
	g->ax = _mm256_blendv_pd(g->ax, A1X, ACT);
	g->ay = _mm256_blendv_pd(g->ay, A1Y, ACT);
	g->md2 = _mm256_blendv_pd(g->md2, MD2, ACT);
	g->sig = _mm256_castpd_si256(
		_mm256_blendv_pd(_mm256_castsi256_pd(g->sig), _mm256_castsi256_pd(SIG1), ACT));
	return done;
}

/* Redoes the lanes of slow (a bit mask) that crossed a boundary or neared
 * an apex (those of near), by vcross or the resolver; the others take the
 * plain step's end n. */
__attribute__((target("avx2"), noinline)) static void vslow(vgroup *g, const vgroup *n, vlists L,
                                                            __m256i CNT, int slow, int near,
                                                            const vconst *c, const plenum_model *m)
{
	vgroup cur = *g;
	int done = vcross(&cur, n, L, CNT, slow & ~near, c, m);
	int rest = slow & ~done;
	if (rest) {
		plenum_state before[LANES] = {{0}}, after[LANES] = {{0}};
		int dummy[LANES] = {0, 0, 0, 0};
		vstore(g, before, dummy);
		vstore(n, after, dummy);
		for (int l = 0; l < LANES; l++) {
			if (!(rest >> l & 1))
				continue;
			plenum_step_end_ e = {after[l].ax, after[l].ay, after[l].md2, after[l].sig};
			after[l] = before[l];
			plenum_verlet_resolve_end_(&after[l], m, c->step, 0, &e);
		}
		vstore(&cur, before, dummy);
		for (int l = 0; l < LANES; l++)
			if (!(rest >> l & 1))
				after[l] = before[l];
		vload(&cur, after, dummy);
	}
	__m256d KEEP = _mm256_castsi256_pd(_mm256_cmpgt_epi64(
		_mm256_and_si256(_mm256_set1_epi64x(slow), c->lanebit), c->izero));
	g->x = _mm256_blendv_pd(n->x, cur.x, KEEP);
	g->y = _mm256_blendv_pd(n->y, cur.y, KEEP);
	g->vx = _mm256_blendv_pd(n->vx, cur.vx, KEEP);
	g->vy = _mm256_blendv_pd(n->vy, cur.vy, KEEP);
	g->ax = _mm256_blendv_pd(n->ax, cur.ax, KEEP);
	g->ay = _mm256_blendv_pd(n->ay, cur.ay, KEEP);
	g->md2 = _mm256_blendv_pd(n->md2, cur.md2, KEEP);
	g->sig = _mm256_castpd_si256(_mm256_blendv_pd(_mm256_castsi256_pd(n->sig),
	                                              _mm256_castsi256_pd(cur.sig), KEEP));
}

/* A step's end: the new acceleration and velocity, or the resolver for the
 * lanes that crossed a cone boundary or came near an apex. */
__attribute__((target("avx2"), always_inline)) static inline void
vend(vgroup *g, const vconst *c, const plenum_model *m, const vwork *w)
{
	__m256d A1X = _mm256_sub_pd(w->SX, _mm256_mul_pd(c->w2, w->X1));
	__m256d A1Y = _mm256_sub_pd(w->SY, _mm256_mul_pd(c->w2, w->Y1));
	__m256d ZONE2 = _mm256_add_pd(_mm256_mul_pd(c->z2h2, _mm256_add_pd(_mm256_mul_pd(w->VHX, w->VHX),
	                                                                   _mm256_mul_pd(w->VHY, w->VHY))),
	                              c->afh4);
	__m256d NEAR = _mm256_or_pd(_mm256_cmp_pd(w->MD2, ZONE2, _CMP_LT_OQ),
	                            _mm256_cmp_pd(g->md2, ZONE2, _CMP_LT_OQ));
	__m256d SLOW = _mm256_or_pd(NEAR,
	                            _mm256_xor_pd(_mm256_castsi256_pd(_mm256_cmpeq_epi64(w->SIG1, g->sig)),
	                                          _mm256_castsi256_pd(c->ones)));
	int slow = _mm256_movemask_pd(SLOW);
	int near = _mm256_movemask_pd(NEAR);
	__m256d VX1 = _mm256_add_pd(w->VHX, _mm256_mul_pd(c->hh, A1X));
	__m256d VY1 = _mm256_add_pd(w->VHY, _mm256_mul_pd(c->hh, A1Y));
	if (slow) {
		vgroup n = *g;
		n.x = w->X1;
		n.y = w->Y1;
		n.vx = VX1;
		n.vy = VY1;
		n.ax = A1X;
		n.ay = A1Y;
		n.md2 = w->MD2;
		n.sig = w->SIG1;
		/* Through a copy, so that the group itself stays in registers. */
		vgroup cur = *g;
		vlists L = {{w->list[0], w->list[1], w->list[2], w->list[3]}, w->maxc, w->atstart};
		/* The trips counted CNT down by maxc. */
		__m256i CNT = _mm256_add_epi64(w->CNT, _mm256_set1_epi64x((long long)w->maxc));
		vslow(&cur, &n, L, CNT, slow, near, c, m);
		*g = cur;
		/* Only a step through the resolver changes the cones that cover a
		 * lane, so only then can a lane come under a cone for the first
		 * time (every lane starts with act covering its start). */
		g->act = _mm256_or_si256(g->act,
		                         _mm256_xor_si256(_mm256_cmpeq_epi64(g->sig, c->izero), c->ones));
	} else {
		g->x = w->X1;
		g->y = w->Y1;
		g->vx = VX1;
		g->vy = VY1;
		g->ax = A1X;
		g->ay = A1Y;
		g->md2 = w->MD2;
	}
}

/* One step of two groups of four lanes, the scalar step's arithmetic lane
 * by lane.  The groups' lookups come first, so that one group's square
 * roots and divisions can run while the other's candidates load. */
__attribute__((target("avx2"), always_inline)) static inline void vstep2(vgroup *a, vgroup *b,
                                                                         const vconst *c,
                                                                         const plenum_model *m)
{
	vwork wa, wb;
	vbegin(a, c, m, &wa);
	vbegin(b, c, m, &wb);
	/* One group's candidates, then the other's: the out-of-order core
	 * overlaps the two chains all the same, and a group's sums stay in
	 * registers (both groups' at once do not fit in sixteen). */
	for (uint32_t i = 0; i < wa.maxc; i++)
		vtrip(&wa, c, i);
	for (uint32_t i = 0; i < wb.maxc; i++)
		vtrip(&wb, c, i);
	vend(a, c, m, &wa);
	vend(b, c, m, &wb);
}

/* The constants of the lanes' steps of length h. */
__attribute__((target("avx2"))) static void vconst_init(vconst *c, const plenum_model *m, double h)
{
	double h2 = h * h;
	c->h = _mm256_set1_pd(h);
	c->hh = _mm256_set1_pd(0.5 * h);
	c->h2 = _mm256_set1_pd(h2);
	c->near2 = _mm256_set1_pd(m->gnear2);
	c->w2 = _mm256_set1_pd(m->w2);
	c->rc2 = _mm256_set1_pd(m->rc2);
	c->zero = _mm256_setzero_pd();
	c->gx0 = _mm256_set1_pd(m->gx0);
	c->gy0 = _mm256_set1_pd(m->gy0);
	c->ginv = _mm256_set1_pd(m->ginv);
	c->nx1 = _mm256_set1_pd(m->gnx > 0 ? (double)(m->gnx - 1) : 0.0);
	c->ny1 = _mm256_set1_pd(m->gny > 0 ? (double)(m->gny - 1) : 0.0);
	c->z2h2 = _mm256_set1_pd((PLENUM_APEX_ZONE * PLENUM_APEX_ZONE) * h2);
	c->afh4 = _mm256_set1_pd(m->afloor * (h2 * h2));
	c->izero = _mm256_setzero_si256();
	c->half = _mm256_set1_pd(0.5);
	c->one = _mm256_set1_pd(1.0);
	c->two = _mm256_set1_pd(2.0);
	c->twohalf = _mm256_set1_pd(2.5);
	c->tol = _mm256_set1_pd(h * 1e-12);
	c->sign = _mm256_set1_pd(-0.0);
	c->zone = _mm256_set1_pd(PLENUM_APEX_ZONE * PLENUM_APEX_ZONE);
	c->afloor = _mm256_set1_pd(m->afloor);
	c->ione = _mm256_set1_epi64x(1);
	c->lanebit = _mm256_setr_epi64x(1, 2, 4, 8);
	c->ones = _mm256_set1_epi64x(-1);
	c->gnx = _mm_set1_epi32(m->gnx);
	c->step = h;
}

/* The n steps of schedule s in the lanes, which stay in registers from one
 * chunk to the next: after a chunk the positions go to the states for the
 * schedule's samplers, the whole states only when the schedule asks for
 * them (and come back after it).  The same states as steps_lanes gives
 * chunk by chunk. */
__attribute__((target("avx2"))) static void run_avx2(plenum_state *st, int *acted,
                                                     const plenum_model *m, double h, long long n,
                                                     const plenum_lane_schedule_ *s)
{
	vconst c;
	vconst_init(&c, m, h);
	vgroup a, b;
	vload(&a, st, acted);
	vload(&b, st + LANES, acted + LANES);
	for (long long k = 0; k < n;) {
		long long next = s->next(s->ctx);
		for (long long j = k; j < next; j++)
			vstep2(&a, &b, &c, m);
		double elapsed = (double)(next - k) * h;
		k = next;
		for (int l = 0; l < ALL_LANES; l++)
			st[l].t += elapsed;
		int whole = s->whole(s->ctx, k);
		if (whole) {
			vstore(&a, st, acted);
			vstore(&b, st + LANES, acted + LANES);
		} else {
			double xy[4][LANES];
			_mm256_storeu_pd(xy[0], a.x);
			_mm256_storeu_pd(xy[1], a.y);
			_mm256_storeu_pd(xy[2], b.x);
			_mm256_storeu_pd(xy[3], b.y);
			for (int l = 0; l < LANES; l++) {
				st[l].x = xy[0][l];
				st[l].y = xy[1][l];
				st[LANES + l].x = xy[2][l];
				st[LANES + l].y = xy[3][l];
			}
		}
		s->sample(s->ctx, k);
		if (whole) {
			vload(&a, st, acted);
			vload(&b, st + LANES, acted + LANES);
		}
	}
	vstore(&a, st, acted);
	vstore(&b, st + LANES, acted + LANES);
}

static int avx2_present;
static pthread_once_t avx2_once = PTHREAD_ONCE_INIT;

static void probe_avx2(void)
{
	__builtin_cpu_init();
	avx2_present = __builtin_cpu_supports("avx2") ? 1 : 0;
}

static int have_avx2(void)
{
	pthread_once(&avx2_once, probe_avx2);
	return avx2_present;
}
#endif

/* n steps of every lane, one after another: the paper's scheme, or the
 * physical model's Verlet step through the grid or (reference) over every
 * hole; batch_avx2 gives the same states. */
static void steps_lanes(plenum_state *st, const plenum_model *m, const plenum_integrator *integ,
                        double h, long long n, int reference, int *acted)
{
	if (m->kind != PLENUM_MODEL_PHYSICAL) {
		for (int l = 0; l < ALL_LANES; l++)
			for (long long k = 0; k < n; k++) {
				integ->step(&st[l], m, h, NULL, NULL);
				acted[l] |= st[l].sig != 0;
			}
		return;
	}
	steps_scalar(st, m, h, n, reference, acted);
}

void plenum_lanes_run_(plenum_state *st, int *acted, const plenum_model *m,
                       const plenum_integrator *integ, double h, long long n, int reference,
                       const plenum_lane_schedule_ *s)
{
#ifdef HAVE_AVX2_PATH
	/* The lanes run in AVX2 registers for the physical model's undamped
	 * grid steps; everything else one lane at a time. */
	if (m->kind == PLENUM_MODEL_PHYSICAL && !reference && m->gamma == 0.0 && have_avx2()) {
		run_avx2(st, acted, m, h, n, s);
		return;
	}
#endif
	for (long long k = 0; k < n;) {
		long long next = s->next(s->ctx);
		steps_lanes(st, m, integ, h, next - k, reference, acted);
		k = next;
		s->sample(s->ctx, k);
	}
}
