/* Shared by the example programs (not part of the library): strict parsing of command-line values,
 * and the morphology a champion file records. Every program reports bad usage the same way:
 *   PROG: OPTION expects a whole number in [LO, HI], not 'TEXT'        (exit status 2)
 * Set cli_prog to the program's name first. */
#ifndef NB_EXAMPLES_CLI_H
#define NB_EXAMPLES_CLI_H

#include <cjson/cJSON.h>
#include "neatbiped/io.h"
#include "neatbiped/trial.h"

#include <ctype.h>
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *cli_prog = "program";

/* The whole text must be a base-10 integer in [lo, hi]. Returns 0, or -1 after the message. */
static inline int cli_long(const char *opt, const char *v, long lo, long hi, long *out)
{
    char *end;
    long x;
    errno = 0;
    x = strtol(v, &end, 10);
    if (errno || end == v || *end || isspace((unsigned char)v[0]) || x < lo || x > hi) {
        fprintf(stderr, "%s: %s expects a whole number in [%ld, %ld], not '%s'\n", cli_prog, opt, lo, hi, v);
        return -1;
    }
    *out = x;
    return 0;
}

/* The whole text must be a finite number in [lo, hi] ("nan" and "inf" are refused). */
static inline int cli_double(const char *opt, const char *v, double lo, double hi, double *out)
{
    char *end;
    double x;
    errno = 0;
    x = strtod(v, &end);
    if (errno || end == v || *end || isspace((unsigned char)v[0]) || !(x >= lo && x <= hi)) {
        fprintf(stderr, "%s: %s expects a number in [%g, %g], not '%s'\n", cli_prog, opt, lo, hi, v);
        return -1;
    }
    *out = x;
    return 0;
}

/* A seed: a base-10 integer in [0, 2^64 - 1], digits only (no sign, no leading blank). */
static inline int cli_u64(const char *opt, const char *v, uint64_t *out)
{
    char *end;
    unsigned long long x;
    errno = 0;
    x = strtoull(v, &end, 10);
    if (errno || end == v || *end || !isdigit((unsigned char)v[0])) {   /* strtoull skips blanks, wraps "-1" */
        fprintf(stderr, "%s: %s expects a whole number in [0, 18446744073709551615], not '%s'\n", cli_prog, opt, v);
        return -1;
    }
    *out = (uint64_t)x;
    return 0;
}

/* The morphology a champion file records ("provenance.morph", as evolve writes it, or a top-level
 * "morph"), into buf. Returns 1 if the file records one, 0 otherwise (a plain genome file, or
 * unreadable: the caller's loader says why). */
static inline int cli_champion_morph(const char *path, char *buf, size_t size)
{
    char *text = NULL;
    cJSON *doc;
    const cJSON *prov, *m;
    int ok = 0;
    if (nb_file_read(path, &text, NULL, NULL, 0) != NB_OK) return 0;
    doc = cJSON_Parse(text);
    prov = doc ? cJSON_GetObjectItemCaseSensitive(doc, "provenance") : NULL;
    m = prov ? cJSON_GetObjectItemCaseSensitive(prov, "morph") : NULL;
    if (!m && doc) m = cJSON_GetObjectItemCaseSensitive(doc, "morph");
    if (cJSON_IsString(m) && strlen(m->valuestring) < size) {
        strcpy(buf, m->valuestring);
        ok = 1;
    }
    cJSON_Delete(doc);
    nb_free(text);
    return ok;
}

/* The trial settings a champion file records ("trial", as evolve writes it) into *out (which the
 * caller has set to its defaults). Returns 1 if the file records them, 0 if it records none (a plain
 * genome file, or unreadable: the caller's loader says why), -1 if they are refused (msg says why). */
static inline int cli_champion_trial(const char *path, nb_trial_config *out, char *msg, size_t msg_size)
{
    char *text = NULL;
    cJSON *doc;
    int rc = 0;
    if (nb_file_read(path, &text, NULL, NULL, 0) != NB_OK) return 0;
    doc = cJSON_Parse(text);
    if (doc && cJSON_IsObject(cJSON_GetObjectItemCaseSensitive(doc, "trial")))
        rc = nb_trial_config_from_recorded_json(text, out, msg, msg_size) == NB_OK ? 1 : -1;
    cJSON_Delete(doc);
    nb_free(text);
    return rc;
}

/* The data folder (configs/, champions/, ...) as a prefix for paths: $NB_DATA if set; else "data"
 * if the current folder holds data/configs (run from the repository root); else, on Linux, the
 * repository's data/ found from the program's own path (build/bin/PROG -> ../../data), so that a
 * program started from another folder still finds its defaults; else "data" (the caller's open then
 * fails with a message naming the path). */
static inline const char *cli_data_dir(char *buf, size_t size)
{
    const char *env = getenv("NB_DATA");
    if (env && *env) return env;
    if (access("data/configs", F_OK) == 0) return "data";
#ifdef __linux__
    {
        char exe[4096];
        ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
        char *slash;
        int up;
        if (n > 0) {
            exe[n] = '\0';
            for (up = 0; up < 3 && (slash = strrchr(exe, '/')); up++) *slash = '\0';   /* PROG, bin, build */
            if (up == 3 && (size_t)snprintf(buf, size, "%s/data", exe[0] ? exe : "") < size) {
                char probe[4200];
                snprintf(probe, sizeof probe, "%s/configs", buf);
                if (access(probe, F_OK) == 0) return buf;
            }
        }
    }
#endif
    (void)buf;
    (void)size;
    return "data";
}

#endif
