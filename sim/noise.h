/* Seeded pseudo-random numbers for the virtual sensor: xoshiro256** seeded
 * through splitmix64, Gaussian variates by the Box-Muller transform.
 * Everything the bench draws comes from here, so a run with the same seed
 * is reproducible bit for bit (no rand(), no time, no address). */
#ifndef MPUSIM_NOISE_H
#define MPUSIM_NOISE_H

#include <stdint.h>

typedef struct prng {
	uint64_t s[4];
	int have_spare;     /* Box-Muller makes two variates at a time */
	double spare;
} prng_t;

void prng_seed(prng_t *p, uint64_t seed);
uint64_t prng_next(prng_t *p);
/* Uniform in the open interval (0, 1). */
double prng_uniform(prng_t *p);
/* Standard normal N(0, 1). */
double prng_gauss(prng_t *p);

#endif
