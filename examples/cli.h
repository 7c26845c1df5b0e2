/* Shared by the example programs (not part of the library): strict parsing of command-line values,
 * and the morphology a champion file records. Every program reports bad usage the same way:
 *   PROG: OPTION expects a whole number in [LO, HI], not 'TEXT'        (exit status 2)
 * Set cli_prog to the program's name first. Also: reading a file once (cli_read: a pipe works),
 * duplicate JSON members, UTF-8 for JSON output. Champion and checkpoint files are the library's
 * documents (nb_champion_load, nb_checkpoint_load: include/neatbiped/document.h). */
#ifndef NB_EXAMPLES_CLI_H
#define NB_EXAMPLES_CLI_H

#include <cjson/cJSON.h>
#include "neatbiped/io.h"
#include "neatbiped/trial.h"

#include <ctype.h>
#include <stdarg.h>
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *cli_prog = "program";

/* snprintf for messages, which may be cut to the buffer (a long file name): vsnprintf, so that the
 * compiler does not warn of the cut. */
static inline void cli_msg(char *msg, size_t size, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static inline void cli_msg(char *msg, size_t size, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, size, fmt, ap);
    va_end(ap);
}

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

/* Valid UTF-8 for a JSON string: s copied into buf (size > 0) with every byte that does not start a
 * well-formed UTF-8 sequence (a file name from a non-UTF-8 locale, say) replaced by U+FFFD, the
 * replacement character; cut at a character boundary if buf is too small. Returns buf. */
static inline const char *cli_utf8(const char *s, char *buf, size_t size)
{
    const unsigned char *p = (const unsigned char *)s;
    size_t n = 0;
    while (*p) {
        int len = 0, k;
        unsigned c = p[0];
        if (c < 0x80) len = 1;
        else if (c >= 0xC2 && c <= 0xDF) len = 2;
        else if (c >= 0xE0 && c <= 0xEF) len = 3;
        else if (c >= 0xF0 && c <= 0xF4) len = 4;
        for (k = 1; k < len; k++)
            if ((p[k] & 0xC0) != 0x80) len = 0;
        if (len == 3 && ((c == 0xE0 && p[1] < 0xA0) || (c == 0xED && p[1] >= 0xA0))) len = 0;   /* overlong; surrogate */
        if (len == 4 && ((c == 0xF0 && p[1] < 0x90) || (c == 0xF4 && p[1] >= 0x90))) len = 0;   /* overlong; > U+10FFFF */
        if (len == 0) {
            if (n + 3 >= size) break;
            memcpy(buf + n, "\xEF\xBF\xBD", 3);
            n += 3;
            p++;
        } else {
            if (n + (size_t)len >= size) break;
            memcpy(buf + n, p, (size_t)len);
            n += (size_t)len;
            p += len;
        }
    }
    buf[n] = '\0';
    return buf;
}

/* msg begins with the library's name for text it parsed ("genome JSON: ..."): name the file instead. */
static inline void cli_name_source(char *msg, size_t size, const char *generic, const char *path)
{
    char tmp[1024];
    size_t gl = strlen(generic);
    if (!strncmp(msg, generic, gl) && msg[gl] == ':') cli_msg(tmp, sizeof tmp, "%s%s", path, msg + gl);
    else cli_msg(tmp, sizeof tmp, "%s: %s", path, msg);
    cli_msg(msg, size, "%s", tmp);
}

/* A whole file read once, so that a pipe or a FIFO works as input (nb_file_read refuses folders,
 * devices and documents above NB_MAX_DOCUMENT_BYTES); a NUL byte inside is refused, since the JSON
 * reader would stop there. Caller frees *text with nb_free. */
static inline nb_status cli_read(const char *path, char **text, char *msg, size_t size)
{
    size_t len = 0;
    nb_status s = nb_file_read(path, text, &len, msg, size);
    if (s == NB_OK && strlen(*text) != len) {
        cli_msg(msg, size, "%s: a NUL byte at offset %lu: not a JSON text", path, (unsigned long)strlen(*text));
        nb_free(*text);
        *text = NULL;
        s = NB_ERR_PARSE;
    }
    return s;
}

static inline int cli_cmp_name(const void *a, const void *b) { return strcmp(*(const char *const *)a, *(const char *const *)b); }

/* Two members of one object with the same name, anywhere in o (JSON leaves their meaning open: cJSON
 * reads the first, Python the last). Returns 1 after a message naming the name and where it is
 * (where: the place of o, "" for a document); -1 if out of memory. */
static inline int cli_duplicate_member(const cJSON *o, const char *where, char *msg, size_t size)
{
    const cJSON *x;
    int i = 0, k = 0, r = 0;
    if (!cJSON_IsObject(o) && !cJSON_IsArray(o)) return 0;
    if (cJSON_IsObject(o)) {
        const char **names;
        for (x = o->child; x; x = x->next) k++;
        if (k > 1) {
            if (!(names = (const char **)malloc((size_t)k * sizeof *names))) {
                cli_msg(msg, size, "out of memory");
                return -1;
            }
            for (x = o->child; x; x = x->next) names[i++] = x->string ? x->string : "";
            qsort(names, (size_t)k, sizeof *names, cli_cmp_name);
            for (i = 0; i + 1 < k && !r; i++)
                if (!strcmp(names[i], names[i + 1])) {
                    cli_msg(msg, size, "%s%sduplicate member \"%.60s\" (a name may appear once in an object)", where,
                             *where ? ": " : "", names[i]);
                    r = 1;
                }
            free((void *)names);
            if (r) return r;
        }
    }
    for (x = o->child, i = 0; x; x = x->next, i++) {
        char w[256];
        if (!cJSON_IsObject(x) && !cJSON_IsArray(x)) continue;
        if (cJSON_IsObject(o)) snprintf(w, sizeof w, "%s%s%.60s", where, *where ? "." : "", x->string ? x->string : "");
        else snprintf(w, sizeof w, "%s[%d]", where, i);
        if ((r = cli_duplicate_member(x, w, msg, size)) != 0) return r;
    }
    return 0;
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
