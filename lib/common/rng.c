#include "nb_rng.h"
#include "nb_internal.h"

#include <math.h>

NB_HIDDEN double nb_rng_normal(nb_rng *r)
{
    double u, v, s;
    do {
        u = 2.0 * nb_rng_uniform(r) - 1.0;
        v = 2.0 * nb_rng_uniform(r) - 1.0;
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    return u * sqrt(-2.0 * log(s) / s);
}
