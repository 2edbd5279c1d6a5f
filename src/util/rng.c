/* src/util/rng.c: xoshiro256** 1.0 (D. Blackman and S. Vigna, "Scrambled linear
 * pseudorandom number generators", 2018), seeded through splitmix64 as its
 * authors recommend. */
#include <math.h>
#include "plenum/rng.h"

static uint64_t splitmix64(uint64_t *x)
{
	uint64_t z = (*x += 0x9e3779b97f4a7c15ull);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
	return z ^ (z >> 31);
}

void plenum_rng_seed(plenum_rng *r, uint64_t seed)
{
	uint64_t x = seed;
	for (int i = 0; i < 4; i++)
		r->s[i] = splitmix64(&x);
}

void plenum_rng_seed_stream(plenum_rng *r, uint64_t seed, uint64_t stream)
{
	/* Mix the stream index through splitmix64 on its own before combining,
	 * so neighbouring (seed, stream) pairs give unrelated states. */
	uint64_t x = stream ^ 0x5bd1e9955bd1e995ull;
	uint64_t h = splitmix64(&x);
	plenum_rng_seed(r, seed ^ h);
	r->s[3] ^= h;
	if (!(r->s[0] | r->s[1] | r->s[2] | r->s[3]))
		r->s[0] = 1;
}

static inline uint64_t rotl(uint64_t x, int k)
{
	return (x << k) | (x >> (64 - k));
}

uint64_t plenum_rng_next(plenum_rng *r)
{
	uint64_t *s = r->s;
	uint64_t result = rotl(s[1] * 5, 7) * 9;
	uint64_t t = s[1] << 17;
	s[2] ^= s[0];
	s[3] ^= s[1];
	s[1] ^= s[2];
	s[0] ^= s[3];
	s[2] ^= t;
	s[3] = rotl(s[3], 45);
	return result;
}

double plenum_rng_uniform(plenum_rng *r)
{
	return (double)(plenum_rng_next(r) >> 11) * 0x1.0p-53;
}

uint64_t plenum_rng_below(plenum_rng *r, uint64_t n)
{
	/* Reject the lowest 2^64 mod n values so every residue is equally
	 * likely (the OpenBSD arc4random_uniform construction). */
	uint64_t threshold = (0 - n) % n;
	for (;;) {
		uint64_t x = plenum_rng_next(r);
		if (x >= threshold)
			return x % n;
	}
}

double plenum_rng_normal(plenum_rng *r)
{
	double u, v, s;
	do {
		u = 2 * plenum_rng_uniform(r) - 1;
		v = 2 * plenum_rng_uniform(r) - 1;
		s = u * u + v * v;
	} while (s >= 1 || s == 0);
	return u * sqrt(-2 * log(s) / s);
}
