/* src/sim/lanes.c: eight trajectories stepped together, a schedule's
 * chunk at a time: in two groups of four SIMD lanes (AVX2 where the
 * processor has it) through the per-cell candidate lists, or for reference
 * through the plain scalar loop over all holes.  Every lane does the
 * scalar step's operations in the scalar step's order (sim_internal.h and
 * plenum_model_push_), so all paths give bit-identical trajectories. */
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
	__m256d h, hh, h2, w2, zero;
	__m256d pinv, pcells, plast; /* the profile: cells per metre, its cells, the last's index */
	const double (*prof)[4];
	__m256d gx0, gy0, ginv, nx1, ny1, near2; /* the grid */
	__m256i izero, ione;
	__m128i gnx; /* cells per grid row, in each 32-bit lane */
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

/* Candidate i of each lane's list: the four records (hx, hy, ha pinv, 0)
 * transposed. */
typedef struct {
	__m256d hx, hy, ha;
} vrec;

__attribute__((target("avx2"), always_inline)) static inline void
vrecords(const double *const list[LANES], uint32_t i, vrec *r)
{
	/* Written out: a loop over the lanes kept the rows in memory. */
	size_t o4 = PLENUM_REC * (size_t)i;
	__m256d t[4];
	transpose4(_mm256_load_pd(list[0] + o4), _mm256_load_pd(list[1] + o4),
	           _mm256_load_pd(list[2] + o4), _mm256_load_pd(list[3] + o4), t);
	r->hx = t[0];
	r->hy = t[1];
	r->ha = t[2];
}

/* The same for lists that lanes 0 and 1, and 2 and 3, share (a release
 * and its Benettin shadow, a hair apart, in the same cell): two records
 * each loaded once and doubled. */
__attribute__((target("avx2"), always_inline)) static inline void
vrecords_paired(const double *const list[LANES], uint32_t i, vrec *r)
{
	size_t o4 = PLENUM_REC * (size_t)i;
	__m256d qa = _mm256_load_pd(list[0] + o4), qb = _mm256_load_pd(list[2] + o4);
	__m256d lo = _mm256_permute2f128_pd(qa, qb, 0x20), hi = _mm256_permute2f128_pd(qa, qb, 0x31);
	r->hx = _mm256_unpacklo_pd(lo, lo);
	r->hy = _mm256_unpackhi_pd(lo, lo);
	r->ha = _mm256_unpacklo_pd(hi, hi);
}

/* The profile's rows of cells k0-k3, one per lane, gathered into its four
 * coefficients' vectors q. */
__attribute__((target("avx2"), always_inline)) static inline void
vprofile_rows(const vconst *c, uint32_t k0, uint32_t k1, uint32_t k2, uint32_t k3, __m256d q[4])
{
	/* Lanes 0 and 2, 1 and 3 in one vector each, then their low and
	 * high halves: cheaper than a whole transpose. */
	__m256d p02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_load_pd(c->prof[k0])),
	                                   _mm_load_pd(c->prof[k2]), 1);
	__m256d p13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_load_pd(c->prof[k1])),
	                                   _mm_load_pd(c->prof[k3]), 1);
	__m256d r02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_load_pd(c->prof[k0] + 2)),
	                                   _mm_load_pd(c->prof[k2] + 2), 1);
	__m256d r13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_load_pd(c->prof[k1] + 2)),
	                                   _mm_load_pd(c->prof[k3] + 2), 1);
	q[0] = _mm256_unpacklo_pd(p02, p13);
	q[1] = _mm256_unpackhi_pd(p02, p13);
	q[2] = _mm256_unpacklo_pd(r02, r13);
	q[3] = _mm256_unpackhi_pd(r02, r13);
}

/* The profile at U cells of each lane (plenum_profile_at_'s operations):
 * the cell's four coefficients, one row per lane, gathered.  A lane at
 * or past the last cell (outside, masked by the caller) reads the last. */
__attribute__((target("avx2"), always_inline)) static inline __m256d vprofile(const vconst *c,
                                                                              __m256d U, int paired)
{
	__m128i K = _mm256_cvttpd_epi32(_mm256_min_pd(U, c->plast));
	__m256d T = _mm256_sub_pd(U, _mm256_cvtepi32_pd(K));
	/* Two 64-bit moves rather than four 32-bit extractions. */
	uint64_t k01 = (uint64_t)_mm_cvtsi128_si64(K), k23 = (uint64_t)_mm_extract_epi64(K, 1);
	uint32_t k0 = (uint32_t)k01, k1 = (uint32_t)(k01 >> 32);
	uint32_t k2 = (uint32_t)k23, k3 = (uint32_t)(k23 >> 32);
	__m256d q[4];
	if (paired && k0 == k1 && k2 == k3) {
		/* A release and its shadow, a hair apart, nearly always share a
		 * cell: two rows, each doubled. */
		__m256d a = _mm256_load_pd(c->prof[k0]), b = _mm256_load_pd(c->prof[k2]);
		__m256d lo = _mm256_permute2f128_pd(a, b, 0x20), hi = _mm256_permute2f128_pd(a, b, 0x31);
		q[0] = _mm256_unpacklo_pd(lo, lo);
		q[1] = _mm256_unpackhi_pd(lo, lo);
		q[2] = _mm256_unpacklo_pd(hi, hi);
		q[3] = _mm256_unpackhi_pd(hi, hi);
	} else {
		vprofile_rows(c, k0, k1, k2, k3, q);
	}
	__m256d LO = _mm256_add_pd(q[0], _mm256_mul_pd(T, q[1]));
	__m256d HI = _mm256_add_pd(q[2], _mm256_mul_pd(T, q[3]));
	return _mm256_add_pd(LO, _mm256_mul_pd(_mm256_mul_pd(T, T), HI));
}


/* A group's step in progress: the half-step velocity, the end, its
 * candidates and the sums over them so far. */
typedef struct {
	__m256d VHX, VHY, X1, Y1, SX, SY;
	__m256i SIG1, CNT;
	const double *list[LANES];
	uint32_t maxc;
} vwork;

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
	__m256d MOVE2 = _mm256_mul_pd(c->h2, _mm256_add_pd(_mm256_mul_pd(w->VHX, w->VHX),
	                                                   _mm256_mul_pd(w->VHY, w->VHY)));
	if (_mm256_movemask_pd(_mm256_cmp_pd(MOVE2, c->near2, _CMP_NLT_UQ)))
		w->CNT = vcells(c, m, w->X1, w->Y1, w->list, &w->maxc);
	w->SX = c->zero;
	w->SY = c->zero;
	w->SIG1 = c->izero;
}

/* Candidate i of every lane, the trips taken in order from 0: the scalar
 * sum's next term, plenum_model_push_'s operations in its order.  w->CNT
 * counts down the candidates each lane has left. */
__attribute__((target("avx2"), always_inline)) static inline void vtrip(vwork *w, const vconst *c,
                                                                        uint32_t i, int paired)
{
	vrec r;
	if (paired)
		vrecords_paired(w->list, i, &r);
	else
		vrecords(w->list, i, &r);
	__m256d DX = _mm256_sub_pd(w->X1, r.hx), DY = _mm256_sub_pd(w->Y1, r.hy);
	__m256d D2 = _mm256_add_pd(_mm256_mul_pd(DX, DX), _mm256_mul_pd(DY, DY));
	/* No test for a trip with no lane inside: its square root and look-up
	 * cost less than the branch mispredicted. */
	__m256d RHO = _mm256_sqrt_pd(D2);
	__m256d U = _mm256_mul_pd(RHO, c->pinv);
	/* Inside the support, u below the profile's cells; a lane past its
	 * own list reads another cell's record: not its. */
	__m256d IN = _mm256_and_pd(_mm256_cmp_pd(U, c->pcells, _CMP_LT_OQ),
	                           _mm256_castsi256_pd(_mm256_cmpgt_epi64(w->CNT, c->izero)));
	w->CNT = _mm256_sub_epi64(w->CNT, c->ione);
	/* Whether a jet reaches the lane: the lanes need no more of the
	 * membership than that. */
	w->SIG1 = _mm256_or_si256(w->SIG1, _mm256_castpd_si256(IN));
	__m256d POS = _mm256_and_pd(IN, _mm256_cmp_pd(D2, c->zero, _CMP_GT_OQ));
	/* A lane outside adds 0 * DX, a zero of either sign, to a sum that
	 * began at +0: the sum the scalar step takes over its members alone. */
	__m256d F = _mm256_and_pd(_mm256_mul_pd(r.ha, vprofile(c, U, paired)), POS);
	w->SX = _mm256_add_pd(w->SX, _mm256_mul_pd(F, DX));
	w->SY = _mm256_add_pd(w->SY, _mm256_mul_pd(F, DY));
}

/* A group's candidates, in order; the paired loads where the lists allow. */
__attribute__((target("avx2"), always_inline)) static inline void vtrips(vwork *w, const vconst *c)
{
	if (w->list[0] == w->list[1] && w->list[2] == w->list[3])
		for (uint32_t i = 0; i < w->maxc; i++)
			vtrip(w, c, i, 1);
	else
		for (uint32_t i = 0; i < w->maxc; i++)
			vtrip(w, c, i, 0);
}

/* A step's end: the new acceleration and velocity, and the cones that
 * reach each lane. */
__attribute__((target("avx2"), always_inline)) static inline void
vend(vgroup *g, const vconst *c, const vwork *w)
{
	__m256d A1X = _mm256_sub_pd(w->SX, _mm256_mul_pd(c->w2, w->X1));
	__m256d A1Y = _mm256_sub_pd(w->SY, _mm256_mul_pd(c->w2, w->Y1));
	g->x = w->X1;
	g->y = w->Y1;
	g->vx = _mm256_add_pd(w->VHX, _mm256_mul_pd(c->hh, A1X));
	g->vy = _mm256_add_pd(w->VHY, _mm256_mul_pd(c->hh, A1Y));
	g->ax = A1X;
	g->ay = A1Y;
	/* The state's membership: nonzero exactly when a jet reaches the
	 * lane, as the scalar step's sum of keys is (the schedule reads no
	 * more of it). */
	g->sig = w->SIG1;
	g->act = _mm256_or_si256(g->act, w->SIG1);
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
	vtrips(&wa, c);
	vtrips(&wb, c);
	vend(a, c, &wa);
	vend(b, c, &wb);
}

/* The constants of the lanes' steps of length h. */
__attribute__((target("avx2"))) static void vconst_init(vconst *c, const plenum_model *m, double h)
{
	c->h = _mm256_set1_pd(h);
	c->hh = _mm256_set1_pd(0.5 * h);
	c->h2 = _mm256_set1_pd(h * h);
	c->near2 = _mm256_set1_pd(m->gnear2);
	c->w2 = _mm256_set1_pd(m->w2);
	c->zero = _mm256_setzero_pd();
	c->pinv = _mm256_set1_pd(m->pinv);
	c->pcells = _mm256_set1_pd(PLENUM_PROFILE_CELLS);
	c->plast = _mm256_set1_pd(PLENUM_PROFILE_CELLS - 1);
	c->prof = (const double (*)[4])m->prof;
	c->gx0 = _mm256_set1_pd(m->gx0);
	c->gy0 = _mm256_set1_pd(m->gy0);
	c->ginv = _mm256_set1_pd(m->ginv);
	c->nx1 = _mm256_set1_pd(m->gnx > 0 ? (double)(m->gnx - 1) : 0.0);
	c->ny1 = _mm256_set1_pd(m->gny > 0 ? (double)(m->gny - 1) : 0.0);
	c->izero = _mm256_setzero_si256();
	c->ione = _mm256_set1_epi64x(1);
	c->gnx = _mm_set1_epi32(m->gnx);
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
