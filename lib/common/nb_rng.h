/* Deterministic, seedable PRNG (xoshiro256**, seeded by splitmix64). Private.
 * The state is plain data so it can be copied, checkpointed and restored. */
#ifndef NB_RNG_H
#define NB_RNG_H

#include <stdint.h>

typedef struct nb_rng {
    uint64_t s[4];
} nb_rng;

static inline uint64_t nb_rng_splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

/* Seeds from one 64-bit value; a stream id gives independent streams for one seed. */
static inline void nb_rng_seed(nb_rng *r, uint64_t seed, uint64_t stream)
{
    uint64_t x = seed ^ (stream * 0xD1B54A32D192ED03ULL);
    int i;
    for (i = 0; i < 4; i++)
        r->s[i] = nb_rng_splitmix64(&x);
}

static inline uint64_t nb_rng_rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

static inline uint64_t nb_rng_next(nb_rng *r)
{
    uint64_t *s = r->s;
    uint64_t result = nb_rng_rotl(s[1] * 5, 7) * 9;
    uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = nb_rng_rotl(s[3], 45);
    return result;
}

/* Uniform in [0, 1) with 53 random bits. */
static inline double nb_rng_uniform(nb_rng *r)
{
    return (double)(nb_rng_next(r) >> 11) * (1.0 / 9007199254740992.0);
}

/* Uniform integer in [0, n), n > 0, without modulo bias (Lemire). */
static inline uint32_t nb_rng_below(nb_rng *r, uint32_t n)
{
    uint64_t m = (uint64_t)(uint32_t)(nb_rng_next(r) >> 32) * n;
    uint32_t l = (uint32_t)m;
    if (l < n) {
        uint32_t t = (uint32_t)(-n) % n;
        while (l < t) {
            m = (uint64_t)(uint32_t)(nb_rng_next(r) >> 32) * n;
            l = (uint32_t)m;
        }
    }
    return (uint32_t)(m >> 32);
}

/* Standard normal by the polar Box-Muller method (no cached spare: the state stays 4 words). */
__attribute__((visibility("hidden"))) double nb_rng_normal(nb_rng *r);

#endif
