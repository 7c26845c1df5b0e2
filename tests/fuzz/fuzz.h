/* Shared by the fuzz targets (tests/fuzz/fuzz_*.c): each defines LLVMFuzzerTestOneInput, built
 * with clang's libFuzzer by `make fuzz` (ASan + UBSan with float-cast-overflow + leak detection),
 * and with the build's own compiler into a driver that runs files through it
 * (tests/fuzz/replay_main.c: the corpus as a regression test in `make test`). A target must
 * free everything on every path: LeakSanitizer counts a leak as a crash. */
#ifndef NB_FUZZ_H
#define NB_FUZZ_H

#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* The input as a NUL-terminated string (the parsers take C text; a NUL inside ends it early, as it
 * would for a caller's string). Caller frees; NULL if out of memory. */
static inline char *nb_fuzz_text(const uint8_t *data, size_t size)
{
    char *t = (char *)malloc(size + 1);
    if (t) {
        if (size) memcpy(t, data, size);
        t[size] = '\0';
    }
    return t;
}

/* A check that must hold for every input: a broken one is a bug like a crash. */
#define NB_FUZZ_ASSERT(cond) do { if (!(cond)) { fprintf(stderr, "fuzz: %s:%d: %s\n", __FILE__, __LINE__, #cond); abort(); } } while (0)

#endif
