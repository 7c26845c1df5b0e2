/* Test support: the test binaries are linked with -Wl,--wrap=malloc,calloc,realloc,free, so every
 * allocation made by the (static) library passes through here and can be counted or made to fail. */
#ifndef NB_TEST_ALLOC_COUNT_H
#define NB_TEST_ALLOC_COUNT_H

#include <stddef.h>

/* Number of successful malloc/calloc/realloc calls since the program started. */
long nb_test_alloc_count(void);
/* Makes the n-th allocation from now fail (1 = the next one); 0 disables failure injection. */
void nb_test_alloc_fail_after(long n);

#endif
