/* Runs files through a fuzz target without libFuzzer: `fuzz_<target> FILE|FOLDER...` feeds every
 * file (a folder: every file in it) to LLVMFuzzerTestOneInput once. Built with the build's own
 * compiler, so `make test` and `make asan-test` replay the committed corpus (tests/fuzz/corpus,
 * every crash the fuzzer found among it) as a regression test; exits 0 when every input ran. */
#include "fuzz.h"

#include <dirent.h>
#include <stdio.h>
#include <sys/stat.h>

static int run_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    unsigned char *buf = NULL;
    size_t n = 0, cap = 0, got;
    if (!f) { fprintf(stderr, "fuzz replay: cannot open %s\n", path); return -1; }
    do {
        if (cap - n < 65536) {
            unsigned char *nb = (unsigned char *)realloc(buf, cap ? 2 * cap : 65536);
            if (!nb) { free(buf); fclose(f); return -1; }
            buf = nb;
            cap = cap ? 2 * cap : 65536;
        }
        got = fread(buf + n, 1, cap - n, f);
        n += got;
    } while (got > 0);
    fclose(f);
    LLVMFuzzerTestOneInput(buf, n);
    free(buf);
    return 0;
}

static int cmp_names(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

int main(int argc, char **argv)
{
    int i, files = 0, bad = 0;
    for (i = 1; i < argc; i++) {
        struct stat st;
        if (stat(argv[i], &st) != 0) { fprintf(stderr, "fuzz replay: %s: no such file or folder\n", argv[i]); bad = 1; continue; }
        if (S_ISDIR(st.st_mode)) {
            DIR *d = opendir(argv[i]);
            struct dirent *e;
            char **names = NULL;
            int n = 0, k;
            while (d && (e = readdir(d))) {
                char path[4096];
                char **nn;
                if (e->d_name[0] == '.') continue;
                snprintf(path, sizeof path, "%s/%s", argv[i], e->d_name);
                if (stat(path, &st) != 0 || !S_ISREG(st.st_mode)) continue;
                if (!(nn = (char **)realloc(names, (size_t)(n + 1) * sizeof *names))) break;
                names = nn;
                names[n++] = strdup(path);
            }
            if (d) closedir(d);
            if (n) qsort(names, (size_t)n, sizeof *names, cmp_names);   /* the same order on every machine */
            for (k = 0; k < n; k++) {
                if (names[k] && run_file(names[k]) == 0) files++;
                else bad = 1;
                free(names[k]);
            }
            free(names);
        } else if (run_file(argv[i]) == 0) files++;
        else bad = 1;
    }
    printf("%s: %d inputs ran\n", argv[0], files);
    return bad;
}
