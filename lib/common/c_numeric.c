/* Machine-readable text (generated C, MJCF, SVG, morphology names) must use '.' as the decimal
 * point whatever locale the host set with setlocale: nb_c_numeric_enter / _leave bracket such
 * code with the "C" locale for the calling thread only (POSIX uselocale; other threads and the
 * host's global locale are untouched). JSON does not need them (lib/io/json.c writes and reads
 * its numbers itself). */
#include "nb_internal.h"

#include <locale.h>

void nb_c_numeric_enter(nb_c_numeric *s)
{
    /* LC_ALL_MASK with "C": glibc hands back its static C locale, no allocation */
    locale_t c = newlocale(LC_ALL_MASK, "C", (locale_t)0);
    s->c = NULL;
    s->old = NULL;
    if (c == (locale_t)0)
        return; /* cannot happen for "C" on glibc; elsewhere the host's locale stays */
    s->c = (void *)c;
    s->old = (void *)uselocale(c);
}

void nb_c_numeric_leave(nb_c_numeric *s)
{
    if (!s->c)
        return;
    uselocale((locale_t)s->old);
    freelocale((locale_t)s->c);
    s->c = NULL;
}
