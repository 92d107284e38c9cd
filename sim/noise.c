/* xoshiro256** (Blackman and Vigna, 2018) with splitmix64 seeding, and the
 * polar-free Box-Muller transform. Written from the published algorithm
 * descriptions. */
#include <math.h>
#include "noise.h"

static uint64_t splitmix64(uint64_t *x)
{
	uint64_t z = (*x += 0x9E3779B97F4A7C15ULL);
	z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
	z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
	return z ^ (z >> 31);
}

static inline uint64_t rotl(uint64_t x, int k)
{
	return (x << k) | (x >> (64 - k));
}

void prng_seed(prng_t *p, uint64_t seed)
{
	uint64_t x = seed;
	for (int i = 0; i < 4; i++)
		p->s[i] = splitmix64(&x);
	p->have_spare = 0;
	p->spare = 0.0;
}

uint64_t prng_next(prng_t *p)
{
	uint64_t *s = p->s;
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

double prng_uniform(prng_t *p)
{
	/* 53 random bits, shifted by half a step so 0 and 1 never occur. */
	return ((double)(prng_next(p) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double prng_gauss(prng_t *p)
{
	if (p->have_spare) {
		p->have_spare = 0;
		return p->spare;
	}
	double u1 = prng_uniform(p), u2 = prng_uniform(p);
	double r = sqrt(-2.0 * log(u1));
	double a = 2.0 * M_PI * u2;
	p->spare = r * sin(a);
	p->have_spare = 1;
	return r * cos(a);
}
