#include "alloc_count.h"

#include <stdlib.h>

void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t m);
void *__real_realloc(void *p, size_t n);
void __real_free(void *p);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t m);
void *__wrap_realloc(void *p, size_t n);
void __wrap_free(void *p);

static long g_count;
static long g_fail_in;

static int should_fail(void)
{
    if (g_fail_in > 0 && --g_fail_in == 0)
        return 1;
    return 0;
}

long nb_test_alloc_count(void) { return __atomic_load_n(&g_count, __ATOMIC_SEQ_CST); }
void nb_test_alloc_fail_after(long n) { g_fail_in = n; }

void *__wrap_malloc(size_t n)
{
    if (should_fail()) return NULL;
    __atomic_add_fetch(&g_count, 1, __ATOMIC_SEQ_CST);
    return __real_malloc(n);
}

void *__wrap_calloc(size_t n, size_t m)
{
    if (should_fail()) return NULL;
    __atomic_add_fetch(&g_count, 1, __ATOMIC_SEQ_CST);
    return __real_calloc(n, m);
}

void *__wrap_realloc(void *p, size_t n)
{
    if (should_fail()) return NULL;
    __atomic_add_fetch(&g_count, 1, __ATOMIC_SEQ_CST);
    return __real_realloc(p, n);
}

void __wrap_free(void *p) { __real_free(p); }

/* cJSON's allocations go through these wrappers too: the library leaves cJSON's process-wide
 * hooks alone (a host may own them), so the test process installs the library's own. */
void nb__json_install_alloc_hooks(void);
__attribute__((constructor)) static void install_json_hooks(void) { nb__json_install_alloc_hooks(); }
