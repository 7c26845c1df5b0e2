/* JSON serialisation with the system cJSON.
 *
 * Documents (all objects carry "schema" and "version"):
 *   genome      {"schema":"neatbiped.genome","version":1,"num_inputs":NI,"num_outputs":NO,
 *                "nodes":[{"marker":M,"kind":"bias"|"input"|"output"|"hidden","born":G},...],
 *                "conns":[{"marker":M,"from":NODE_MARKER,"to":NODE_MARKER,"weight":W,"born":G},...]}
 *               Connection endpoints are NODE MARKERS (stable identities), not indices.
 *               A document whose "genome" member is an object (a champion file) is read from it.
 *   config      {"schema":"neatbiped.config","version":1,"neat":{<every nb_neat_config field>}}
 *   checkpoint  {"schema":"neatbiped.checkpoint","version":1,"config":{...fields...},
 *                "seed":"<decimal>","rng":["<16 hex>" x4],"generation":G,...,"genomes":[...],
 *                "fitness":[F or null,...],"species_of":[id,...],"species":[...],"best":genome|null}
 * 64-bit numbers (seed, RNG state) are strings. Doubles are written with "%.17g" (cJSON's own
 * printer accepts 15 digits when they compare equal within an epsilon, which does not round-trip)
 * and read with strtod, so every double round-trips bit for bit (-0.0 is read back as -0.0 too,
 * since strtod keeps the sign). The decimal point is always '.', whatever the locale.
 * cJSON's allocations go through this library's malloc/free (cJSON_InitHooks, once), so
 * out-of-memory inside cJSON is reported as NB_ERR_NOMEM like any other. Parse errors are
 * located from cJSON_ParseWithLengthOpts' end pointer, never from the global cJSON_GetErrorPtr. */
#include "neatbiped/io.h"
#include "neatbiped/neat.h"
#include "nb_internal.h"
#include "../neat/neat_internal.h"
#include "../neat/nb_config_fields.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define MSG_MAX 512

/* ------------------------------------------------------------------ allocator hooks */

/* cJSON returns NULL both for bad text and for a failed allocation. cJSON's allocator hooks are
 * process-wide (cJSON_InitHooks), and the system libcjson is shared with the host, so the library
 * never installs them: a host's own hooks stay in force, and memory a host's cJSON allocated is
 * never handed to a free it did not choose. The price: a parse that fails because cJSON ran out
 * of memory reports a parse error (our own allocations still report NB_ERR_NOMEM). The tests,
 * which own their process, install the hooks below (nb__json_install_alloc_hooks) so that they
 * can make cJSON's allocations fail too, and then a failed allocation is noted per thread and the
 * parse reports NB_ERR_NOMEM. */
#if defined(__GNUC__)
static __thread int g_alloc_failed;
#else
static int g_alloc_failed; /* without thread-local storage: correct when single-threaded */
#endif
static void *hook_malloc(size_t n)
{
    void *p = malloc(n);
    if (!p)
        g_alloc_failed = 1;
    return p;
}
static void hook_free(void *p) { free(p); }
NB_HIDDEN void nb__json_install_alloc_hooks(void);
void nb__json_install_alloc_hooks(void)
{
    cJSON_Hooks h;
    h.malloc_fn = hook_malloc;
    h.free_fn = hook_free;
    cJSON_InitHooks(&h);
}

void nb_free(void *p) { free(p); }

/* ------------------------------------------------------------------ files */

/* The most a document may be: NB_MAX_DOCUMENT_BYTES, or the environment's NB_MAX_DOCUMENT_BYTES (a
 * whole number of bytes, 1 ..). 0 with a message if the environment's value is not one. */
static size_t document_limit(const char *path, char *msg, size_t msg_size)
{
    const char *env = getenv("NB_MAX_DOCUMENT_BYTES");
    char *end;
    unsigned long long v;
    if (!env || !*env)
        return (size_t)NB_MAX_DOCUMENT_BYTES;
    errno = 0;
    v = strtoull(env, &end, 10);
    if (errno || *end || end == env || env[0] < '0' || env[0] > '9' || v == 0 || v > (unsigned long long)SIZE_MAX - 1) {
        nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "%s: not read: the environment's NB_MAX_DOCUMENT_BYTES = '%.40s' is not a "
                "whole number of bytes >= 1", path, env);
        return 0;
    }
    return (size_t)v;
}

/* Why a file of this type is not read, or NULL for a regular file or a pipe. */
static const char *special_file(mode_t m)
{
    if (S_ISREG(m) || S_ISFIFO(m))
        return NULL;
    if (S_ISDIR(m))
        return "is a folder, not a file";
    if (S_ISCHR(m))
        return "is a character device, not a regular file or a pipe";
    if (S_ISBLK(m))
        return "is a block device, not a regular file or a pipe";
    if (S_ISSOCK(m))
        return "is a socket, not a regular file or a pipe";
    return "is not a regular file or a pipe";
}

/* Reads a regular file or a pipe (a FIFO, /dev/stdin, bash's <(...)) exactly once, so that a stream
 * can be read; refuses folders and devices (/dev/zero would be read without end) before opening
 * them, and anything larger than max bytes: a regular file by its size, before reading; a pipe as
 * soon as it has given more. */
nb_status nb_file_read_max(const char *path, size_t max, char **text, size_t *len, char *msg, size_t msg_size)
{
    struct stat st;
    const char *why;
    char *buf = NULL;
    size_t n = 0, cap = 0;
    int fd;
    if (text)
        *text = NULL;
    if (len)
        *len = 0;
    if (!path || !text)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_file_read: path or text is NULL");
    if (max == 0 && !(max = document_limit(path, msg, msg_size)))
        return NB_ERR_INVALID_ARG;
    if (max >= SIZE_MAX - 1)
        max = SIZE_MAX - 2;
    if (stat(path, &st) != 0)
        return nb_fail(msg, msg_size, NB_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
    if ((why = special_file(st.st_mode)))   /* before open(): opening a device may do something */
        return nb_fail(msg, msg_size, NB_ERR_IO, "%s: %s", path, why);
    do
        fd = open(path, O_RDONLY);   /* a FIFO blocks here until it has a writer */
    while (fd < 0 && errno == EINTR);
    if (fd < 0)
        return nb_fail(msg, msg_size, NB_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
    if (fstat(fd, &st) != 0 || (why = special_file(st.st_mode))) {   /* replaced since the stat */
        nb_status s = nb_fail(msg, msg_size, NB_ERR_IO, "%s: %s", path, why ? why : strerror(errno));
        close(fd);
        return s;
    }
    if (S_ISREG(st.st_mode) && (uintmax_t)st.st_size > (uintmax_t)max) {
        close(fd);
        return nb_fail(msg, msg_size, NB_ERR_IO, "%s: %jd bytes, more than a document may be (%zu bytes: NB_MAX_DOCUMENT_BYTES)",
                       path, (intmax_t)st.st_size, max);
    }
    for (;;) {
        ssize_t got;
        if (cap - n < 2) {   /* room for one more byte and the NUL */
            size_t nc = cap ? cap * 2 : (S_ISREG(st.st_mode) ? (size_t)st.st_size + 2 : 65536);
            char *nb;
            if (nc < cap || nc > max + 2)
                nc = max + 2;   /* enough to see one byte too many */
            if (nc <= cap) {
                free(buf);
                close(fd);
                return nb_fail(msg, msg_size, NB_ERR_IO, "%s: more than a document may be (%zu bytes: NB_MAX_DOCUMENT_BYTES)",
                               path, max);
            }
            if (!(nb = (char *)realloc(buf, nc))) {
                free(buf);
                close(fd);
                return nb_fail(msg, msg_size, NB_ERR_NOMEM, "%s: out of memory reading the file", path);
            }
            buf = nb;
            cap = nc;
        }
        got = read(fd, buf + n, cap - n - 1);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0) {
            nb_status s = nb_fail(msg, msg_size, NB_ERR_IO, "%s: read error: %s", path, strerror(errno));
            free(buf);
            close(fd);
            return s;
        }
        if (got == 0)
            break;
        n += (size_t)got;
        if (n > max) {
            free(buf);
            close(fd);
            return nb_fail(msg, msg_size, NB_ERR_IO, "%s: more than a document may be (%zu bytes: NB_MAX_DOCUMENT_BYTES)", path,
                           max);
        }
    }
    close(fd);
    buf[n] = '\0';
    *text = buf;
    if (len)
        *len = n;
    return NB_OK;
}

nb_status nb_file_read(const char *path, char **text, size_t *len, char *msg, size_t msg_size)
{
    return nb_file_read_max(path, 0, text, len, msg, msg_size);
}

nb_status nb__file_write_tmp(const char *path, const char *text, size_t len, char **tmp_out, char *msg, size_t msg_size)
{
    char *tmp;
    size_t pl;
    int fd;
    const char *p;
    size_t left;
    struct stat old;
    mode_t mode = 0644;   /* a new file's mode; a replaced file keeps its own */
    *tmp_out = NULL;
    if (!path || (!text && len))
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_file_write_atomic: path or text is NULL");
    pl = strlen(path);
    if (!(tmp = (char *)malloc(pl + 16)))
        return nb_fail(msg, msg_size, NB_ERR_NOMEM, "%s: out of memory", path);
    memcpy(tmp, path, pl);
    memcpy(tmp + pl, ".tmp.XXXXXX", 12);
    if (stat(path, &old) == 0 && S_ISREG(old.st_mode))
        mode = old.st_mode & 0777;   /* not setuid, setgid or sticky */
    if ((fd = mkstemp(tmp)) < 0) {   /* a unique name: two writers, threads or processes, never meet */
        nb_status s = nb_fail(msg, msg_size, NB_ERR_IO, "%s: cannot create a temporary file beside it: %s", path,
                              strerror(errno));
        free(tmp);
        return s;
    }
    for (p = text, left = len; left > 0;) {
        ssize_t w = write(fd, p, left);
        if (w < 0) {
            nb_status s;
            if (errno == EINTR)
                continue;
            s = nb_fail(msg, msg_size, NB_ERR_IO, "%s: write failed: %s", path, strerror(errno));
            close(fd);
            unlink(tmp);
            free(tmp);
            return s;
        }
        p += w;
        left -= (size_t)w;
    }
    if (fchmod(fd, mode) != 0 || fsync(fd) != 0) {
        nb_status s = nb_fail(msg, msg_size, NB_ERR_IO, "%s: cannot write the temporary file %s: %s", path, tmp,
                              strerror(errno));
        close(fd);
        unlink(tmp);
        free(tmp);
        return s;
    }
    if (close(fd) != 0) {
        nb_status s = nb_fail(msg, msg_size, NB_ERR_IO, "%s: cannot write the temporary file %s: %s", path, tmp,
                              strerror(errno));
        unlink(tmp);
        free(tmp);
        return s;
    }
    *tmp_out = tmp;
    return NB_OK;
}

nb_status nb__file_commit(char *tmp, const char *path, char *msg, size_t msg_size)
{
    size_t pl = strlen(path);
    int fd;
    if (rename(tmp, path) != 0) {
        nb_status s = nb_fail(msg, msg_size, NB_ERR_IO, "%s: cannot replace the file: %s", path, strerror(errno));
        unlink(tmp);
        free(tmp);
        return s;
    }
    free(tmp);
    /* make the rename durable: fsync the folder (best effort) */
    {
        char *dir = (char *)malloc(pl + 2);
        if (dir) {
            char *slash;
            memcpy(dir, path, pl + 1);
            slash = strrchr(dir, '/');
            if (slash) {
                if (slash == dir)
                    slash[1] = '\0';
                else
                    *slash = '\0';
            } else
                strcpy(dir, ".");
            fd = open(dir, O_RDONLY);
            if (fd >= 0) {
                (void)fsync(fd);
                close(fd);
            }
            free(dir);
        }
    }
    return NB_OK;
}

nb_status nb_file_write_atomic(const char *path, const char *text, size_t len, char *msg, size_t msg_size)
{
    char *tmp;
    nb_status s = nb__file_write_tmp(path, text, len, &tmp, msg, msg_size);
    return s == NB_OK ? nb__file_commit(tmp, path, msg, msg_size) : s;
}

/* ------------------------------------------------------------------ helpers */

typedef struct ctx {
    const char *src; /* file name or "json" */
    char *msg;
    size_t msg_size;
} ctx;

static nb_status cfail(const ctx *c, nb_status s, const char *where, const char *fmt, ...) NB_PRINTF(4, 5);
static nb_status cfail(const ctx *c, nb_status s, const char *where, const char *fmt, ...)
{
    char body[MSG_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(body, sizeof body, fmt, ap);
    va_end(ap);
    return nb_fail(c->msg, c->msg_size, s, "%s: %s%s%s", c->src, where ? where : "", where && *where ? ": " : "", body);
}

static nb_status nomem(const ctx *c) { return cfail(c, NB_ERR_NOMEM, "", "out of memory"); }

static ctx make_ctx(const char *src, char *msg, size_t msg_size)
{
    ctx c;
    c.src = src;
    c.msg = msg;
    c.msg_size = msg_size;
    return c;
}

/* Every *_load: the file's text, parsed by one of the *_from_text functions (adapted to void *). */
typedef nb_status (*from_text_fn)(const ctx *c, const char *json, void *out);
static nb_status load_file(const char *path, from_text_fn parse_text, void *out, char *msg, size_t msg_size)
{
    char *text;
    nb_status st;
    ctx c;
    size_t len;
    if ((st = nb_file_read(path, &text, &len, msg, msg_size)) != NB_OK)
        return st;
    c = make_ctx(path, msg, msg_size);
    if (strlen(text) != len)   /* the parser would stop there and ignore the rest */
        st = cfail(&c, NB_ERR_PARSE, "", "a NUL byte at offset %zu: not a JSON text", strlen(text));
    else
        st = parse_text(&c, text, out);
    nb_free(text);
    return st;
}

/* The end of every *_save: text s (owned, from a *_to_json that returned st) written atomically. */
static nb_status save_text(nb_status st, char *s, const char *path, char *msg, size_t msg_size)
{
    if (st == NB_OK)
        st = nb_file_write_atomic(path, s, strlen(s), msg, msg_size);
    nb_free(s);
    return st;
}

/* A double as a raw JSON number: %.17g with '.' as the decimal point whatever the locale. */
static cJSON *make_double(double v)
{
    char buf[40];
    char *q;
    snprintf(buf, sizeof buf, "%.17g", v);
    for (q = buf; *q; q++)
        if (!((*q >= '0' && *q <= '9') || *q == '-' || *q == '+' || *q == 'e' || *q == 'E'))
            *q = '.';
    return cJSON_CreateRaw(buf);
}

static int add_double(cJSON *o, const char *name, double v)
{
    cJSON *x = make_double(v);
    if (!x)
        return -1;
    if (!cJSON_AddItemToObject(o, name, x)) {
        cJSON_Delete(x);
        return -1;
    }
    return 0;
}

static int add_num(cJSON *o, const char *name, double v) { return cJSON_AddNumberToObject(o, name, v) ? 0 : -1; }
static int add_str(cJSON *o, const char *name, const char *v) { return cJSON_AddStringToObject(o, name, v) ? 0 : -1; }

/* See nb_internal.h. */
int nb__json_add_item(cJSON *o, const char *name, cJSON *x)
{
    if (!x)
        return -1;
    if (!cJSON_AddItemToObject(o, name, x)) {
        cJSON_Delete(x);
        return -1;
    }
    return 0;
}
#define add_item nb__json_add_item

static int push(cJSON *a, cJSON *x)
{
    if (!x)
        return -1;
    if (!cJSON_AddItemToArray(a, x)) {
        cJSON_Delete(x);
        return -1;
    }
    return 0;
}

char *nb__json_print(const cJSON *item)
{
    char *s = cJSON_PrintUnformatted(item), *copy;
    size_t n;
    if (!s)
        return NULL;
    n = strlen(s) + 1;
    copy = (char *)malloc(n);
    if (copy)
        memcpy(copy, s, n);
    cJSON_free(s);
    return copy;
}

static nb_status to_text(const ctx *c, cJSON *root, char **json)
{
    char *s = nb__json_print(root);
    cJSON_Delete(root);
    if (!s)
        return nomem(c);
    *json = s;
    return NB_OK;
}

static int cmp_str_ptr(const void *a, const void *b) { return strcmp(*(const char *const *)a, *(const char *const *)b); }

/* See nb_internal.h. */
int nb__json_duplicate_member(const cJSON *o, char *where, size_t wsize, const char **name)
{
    const cJSON *x;
    size_t wl = strlen(where);
    int k = 0, i, r;
    if (cJSON_IsObject(o)) {
        for (x = o->child; x; x = x->next)
            k++;
        if (k > 1) {
            const char *small[16], **names = k <= 16 ? small : (const char **)malloc((size_t)k * sizeof *names);
            if (!names)
                return -1;
            i = 0;
            for (x = o->child; x; x = x->next)
                names[i++] = x->string ? x->string : "";
            qsort(names, (size_t)k, sizeof *names, cmp_str_ptr);
            for (i = 0, r = 0; i + 1 < k && !r; i++)
                if (!strcmp(names[i], names[i + 1])) {
                    r = 1;
                    *name = names[i];
                }
            if (names != small)
                free((void *)names);
            if (r)
                return 1;
        }
    }
    if (!cJSON_IsObject(o) && !cJSON_IsArray(o))
        return 0;
    for (x = o->child, i = 0; x; x = x->next, i++) {
        if (!cJSON_IsObject(x) && !cJSON_IsArray(x))
            continue;
        if (cJSON_IsObject(o))
            snprintf(where + wl, wsize - wl, "%s%.60s", wl ? "." : "", x->string ? x->string : "");
        else
            snprintf(where + wl, wsize - wl, "[%d]", i);
        if ((r = nb__json_duplicate_member(x, where, wsize, name)) != 0)
            return r;
        where[wl] = '\0';
    }
    return 0;
}

/* Nesting depth of text at its offset end (brackets outside strings), for the message of a
 * document nested deeper than cJSON reads (CJSON_NESTING_LIMIT, 1000). */
static long depth_at(const char *text, const char *end)
{
    long d = 0, most = 0;
    int in_str = 0;
    const char *q;
    for (q = text; q < end; q++) {
        if (in_str) {
            if (*q == '\\' && q + 1 < end)
                q++;
            else if (*q == '"')
                in_str = 0;
        } else if (*q == '"')
            in_str = 1;
        else if (*q == '{' || *q == '[') {
            if (++d > most)
                most = d;
        } else if (*q == '}' || *q == ']')
            d--;
    }
    return most;
}

static nb_status parse(const ctx *c, const char *text, cJSON **out)
{
    const char *end = NULL;
    cJSON *root;
    size_t len;
    *out = NULL;
    if (!text)
        return cfail(c, NB_ERR_INVALID_ARG, "", "JSON text is NULL");
    len = strlen(text);
    g_alloc_failed = 0;
    root = cJSON_ParseWithLengthOpts(text, len + 1, &end, 1);
    if (!root && g_alloc_failed)
        return nomem(c);
    if (!root) {
        long line = 1, col = 1;
        const char *q;
        size_t off;
        if (!end || end < text || end > text + len)
            end = text + len;
        for (q = text; q < end; q++) {
            if (*q == '\n') {
                line++;
                col = 1;
            } else
                col++;
        }
        off = (size_t)(end - text);
        if (off < len && depth_at(text, end + 1) > CJSON_NESTING_LIMIT)
            return cfail(c, NB_ERR_PARSE, "", "JSON nested deeper than %d levels at line %ld column %ld (the reader's limit)",
                         CJSON_NESTING_LIMIT, line, col);
        if (off >= len)
            return cfail(c, NB_ERR_PARSE, "", "malformed or truncated JSON: unexpected end at line %ld column %ld", line, col);
        return cfail(c, NB_ERR_PARSE, "", "malformed JSON at line %ld column %ld (near '%.12s')", line, col, end);
    }
    {
        char where[256] = "";
        const char *name = NULL;
        int r = nb__json_duplicate_member(root, where, sizeof where, &name);
        if (r != 0) {
            nb_status s = r < 0 ? nomem(c)
                                : cfail(c, NB_ERR_PARSE, where, "duplicate member \"%.60s\" (a name may appear once in an object)",
                                        name);
            cJSON_Delete(root);   /* after the message: name points into it */
            return s;
        }
    }
    *out = root;
    return NB_OK;
}

static const cJSON *member(const cJSON *o, const char *name) { return cJSON_GetObjectItemCaseSensitive(o, name); }

static nb_status get_number(const ctx *c, const cJSON *o, const char *where, const char *name, double *out)
{
    const cJSON *x = member(o, name);
    if (!x)
        return cfail(c, NB_ERR_SCHEMA, where, "missing field \"%s\"", name);
    if (!cJSON_IsNumber(x))
        return cfail(c, NB_ERR_SCHEMA, where, "field \"%s\" must be a number", name);
    if (!isfinite(x->valuedouble))
        return cfail(c, NB_ERR_SCHEMA, where, "field \"%s\" is not finite", name);
    *out = x->valuedouble;
    return NB_OK;
}

static nb_status get_intr(const ctx *c, const cJSON *o, const char *where, const char *name, double lo, double hi,
                          double *out)
{
    double v = 0.0;
    nb_status s = get_number(c, o, where, name, &v);
    if (s != NB_OK)
        return s;
    if (v != floor(v))
        return cfail(c, NB_ERR_SCHEMA, where, "field \"%s\" = %.17g must be an integer", name, v);
    if (v < lo || v > hi)
        return cfail(c, NB_ERR_SCHEMA, where, "field \"%s\" = %.17g out of range [%.17g, %.17g]", name, v, lo, hi);
    *out = v;
    return NB_OK;
}

static nb_status get_int(const ctx *c, const cJSON *o, const char *where, const char *name, int lo, int hi, int *out)
{
    double v = 0.0;
    nb_status s = get_intr(c, o, where, name, lo, hi, &v);
    if (s == NB_OK)
        *out = (int)v;
    return s;
}

static nb_status get_u32(const ctx *c, const cJSON *o, const char *where, const char *name, uint32_t *out)
{
    double v = 0.0;
    nb_status s = get_intr(c, o, where, name, 0, 4294967295.0, &v);
    if (s == NB_OK)
        *out = (uint32_t)v;
    return s;
}

static nb_status get_u64str(const ctx *c, const cJSON *o, const char *where, const char *name, int hex, uint64_t *out)
{
    const cJSON *x = member(o, name);
    const char *s;
    uint64_t v = 0;
    int nd = 0;
    if (!x)
        return cfail(c, NB_ERR_SCHEMA, where, "missing field \"%s\"", name);
    if (!cJSON_IsString(x))
        return cfail(c, NB_ERR_SCHEMA, where, "field \"%s\" must be a string holding a 64-bit %s number", name,
                     hex ? "hexadecimal" : "decimal");
    for (s = x->valuestring; *s; s++, nd++) {
        int d;
        if (*s >= '0' && *s <= '9')
            d = *s - '0';
        else if (hex && *s >= 'a' && *s <= 'f')
            d = *s - 'a' + 10;
        else if (hex && *s >= 'A' && *s <= 'F')
            d = *s - 'A' + 10;
        else
            return cfail(c, NB_ERR_SCHEMA, where, "field \"%s\" = \"%.40s\" is not a %s number", name, x->valuestring,
                         hex ? "hexadecimal" : "decimal");
        if (hex) {
            if (nd >= 16)
                return cfail(c, NB_ERR_SCHEMA, where, "field \"%s\" = \"%.40s\" exceeds 64 bits", name, x->valuestring);
            v = v * 16 + (uint64_t)d;
        } else {
            if (v > (UINT64_MAX - (uint64_t)d) / 10)
                return cfail(c, NB_ERR_SCHEMA, where, "field \"%s\" = \"%.40s\" exceeds 64 bits", name, x->valuestring);
            v = v * 10 + (uint64_t)d;
        }
    }
    if (nd == 0)
        return cfail(c, NB_ERR_SCHEMA, where, "field \"%s\" is an empty string", name);
    *out = v;
    return NB_OK;
}

static nb_status check_header(const ctx *c, const cJSON *o, const char *schema, int version)
{
    const cJSON *s, *v;
    if (!cJSON_IsObject(o))
        return cfail(c, NB_ERR_SCHEMA, "", "the document must be a JSON object");
    s = member(o, "schema");
    if (!s)
        return cfail(c, NB_ERR_SCHEMA, "", "missing field \"schema\" (expected \"%s\")", schema);
    if (!cJSON_IsString(s) || strcmp(s->valuestring, schema) != 0)
        return cfail(c, NB_ERR_SCHEMA, "", "field \"schema\" must be \"%s\"", schema);
    v = member(o, "version");
    if (!v || !cJSON_IsNumber(v))
        return cfail(c, NB_ERR_SCHEMA, "", "missing or non-numeric field \"version\"");
    if (v->valuedouble != (double)version)
        return cfail(c, NB_ERR_VERSION, "", "field \"version\" = %.17g: this library reads version %d", v->valuedouble,
                     version);
    return NB_OK;
}

/* ------------------------------------------------------------------ toolkit for lib/io */

nb_status nb__json_parse(const char *src, const char *text, cJSON **out, char *msg, size_t msg_size)
{
    ctx c = make_ctx(src, msg, msg_size);
    return parse(&c, text, out);
}

nb_status nb__json_fail(const char *src, const char *where, nb_status s, char *msg, size_t msg_size, const char *fmt, ...)
{
    char body[MSG_MAX];
    va_list ap;
    ctx c = make_ctx(src, msg, msg_size);
    va_start(ap, fmt);
    vsnprintf(body, sizeof body, fmt, ap);
    va_end(ap);
    return cfail(&c, s, where, "%s", body);
}

nb_status nb__json_get_number(const char *src, const cJSON *o, const char *where, const char *name, double lo, double hi,
                              int whole, double *out, char *msg, size_t msg_size)
{
    ctx c = make_ctx(src, msg, msg_size);
    double v = 0.0;
    nb_status s;
    if (whole)
        return get_intr(&c, o, where, name, lo, hi, out);
    if ((s = get_number(&c, o, where, name, &v)) != NB_OK)
        return s;
    if (v < lo || v > hi)
        return cfail(&c, NB_ERR_SCHEMA, where, "field \"%s\" = %.17g out of range [%.17g, %.17g]", name, v, lo, hi);
    *out = v;
    return NB_OK;
}

nb_status nb__json_get_u64(const char *src, const cJSON *o, const char *where, const char *name, uint64_t *out,
                           char *msg, size_t msg_size)
{
    ctx c = make_ctx(src, msg, msg_size);
    return get_u64str(&c, o, where, name, 0, out);
}

cJSON *nb__json_double(double v)
{
    return isfinite(v) ? make_double(v) : NULL;
}

static nb_status genome_from_tree(const ctx *c, const cJSON *o, const char *where, nb_genome **out);
static nb_status pop_from_tree(const ctx *c, const cJSON *o, nb_pop **out);

nb_status nb__genome_from_tree(const char *src, const cJSON *o, const char *where, nb_genome **out, char *msg,
                               size_t msg_size)
{
    ctx c = make_ctx(src, msg, msg_size);
    return genome_from_tree(&c, o, where, out);
}

nb_status nb__pop_from_tree(const char *src, const cJSON *o, nb_pop **out, char *msg, size_t msg_size)
{
    ctx c = make_ctx(src, msg, msg_size);
    *out = NULL;
    return pop_from_tree(&c, o, out);
}

/* ------------------------------------------------------------------ genome */

static const char *kind_name(int k)
{
    switch (k) {
    case NB_NODE_BIAS: return "bias";
    case NB_NODE_INPUT: return "input";
    case NB_NODE_OUTPUT: return "output";
    default: return "hidden";
    }
}

static cJSON *genome_tree(const nb_genome *g)
{
    cJSON *o = cJSON_CreateObject(), *nodes, *conns;
    int i;
    if (!o)
        return NULL;
    if (add_str(o, "schema", "neatbiped.genome") || add_num(o, "version", NB_GENOME_SCHEMA_VERSION) ||
        add_num(o, "num_inputs", g->num_inputs) || add_num(o, "num_outputs", g->num_outputs))
        goto fail;
    if (add_item(o, "nodes", nodes = cJSON_CreateArray()))
        goto fail;
    for (i = 0; i < g->num_nodes; i++) {
        cJSON *n = cJSON_CreateObject();
        if (push(nodes, n) || add_num(n, "marker", g->nodes[i].marker) || add_str(n, "kind", kind_name(g->nodes[i].kind)) ||
            add_num(n, "born", g->nodes[i].born))
            goto fail;
    }
    if (add_item(o, "conns", conns = cJSON_CreateArray()))
        goto fail;
    for (i = 0; i < g->num_conns; i++) {
        const nb_conn_gene *cg = &g->conns[i];
        cJSON *n = cJSON_CreateObject();
        if (push(conns, n) || add_num(n, "marker", cg->marker) || add_num(n, "from", cg->from) || add_num(n, "to", cg->to) ||
            add_double(n, "weight", cg->weight) || add_num(n, "born", cg->born))
            goto fail;
    }
    return o;
fail:
    cJSON_Delete(o);
    return NULL;
}

nb_status nb_genome_to_json(const nb_genome *g, char **json, char *msg, size_t msg_size)
{
    ctx c;
    cJSON *t;
    c = make_ctx("nb_genome_to_json", msg, msg_size);
    if (json)
        *json = NULL;
    if (!g || !json)
        return cfail(&c, NB_ERR_INVALID_ARG, "", "genome or json is NULL");
    if (!(t = genome_tree(g)))
        return nomem(&c);
    return to_text(&c, t, json);
}

/* Reads a genome object (header checked). where names its place, e.g. "genomes[3]". */
static nb_status genome_from_tree(const ctx *c, const cJSON *o, const char *where, nb_genome **out)
{
    nb_status s;
    int ni, no, i;
    const cJSON *nodes, *conns, *x;
    nb_genome *g;
    char w[96], inner[MSG_MAX];
    *out = NULL;
    if (!cJSON_IsObject(o))
        return cfail(c, NB_ERR_SCHEMA, where, "a genome must be a JSON object");
    {
        const cJSON *sc = member(o, "schema"), *v = member(o, "version");
        if (!sc || !cJSON_IsString(sc) || strcmp(sc->valuestring, "neatbiped.genome") != 0)
            return cfail(c, NB_ERR_SCHEMA, where, "field \"schema\" must be \"neatbiped.genome\"");
        if (!v || !cJSON_IsNumber(v))
            return cfail(c, NB_ERR_SCHEMA, where, "missing or non-numeric field \"version\"");
        if (v->valuedouble != NB_GENOME_SCHEMA_VERSION)
            return cfail(c, NB_ERR_VERSION, where, "field \"version\" = %.17g: this library reads genome version %d",
                         v->valuedouble, NB_GENOME_SCHEMA_VERSION);
    }
    if ((s = get_int(c, o, where, "num_inputs", 0, 100000, &ni)) || (s = get_int(c, o, where, "num_outputs", 1, 100000, &no)))
        return s;
    nodes = member(o, "nodes");
    conns = member(o, "conns");
    if (!cJSON_IsArray(nodes))
        return cfail(c, NB_ERR_SCHEMA, where, "field \"nodes\" must be an array");
    if (!cJSON_IsArray(conns))
        return cfail(c, NB_ERR_SCHEMA, where, "field \"conns\" must be an array");
    {
        int nn = cJSON_GetArraySize(nodes), nc = cJSON_GetArraySize(conns);
        if (nn > NB_MAX_GENOME_NODES)
            return cfail(c, NB_ERR_SCHEMA, where, "%d nodes: a genome may have at most %d (NB_MAX_GENOME_NODES)", nn,
                         NB_MAX_GENOME_NODES);
        if (nc > NB_MAX_GENOME_CONNS)
            return cfail(c, NB_ERR_SCHEMA, where, "%d connections: a genome may have at most %d (NB_MAX_GENOME_CONNS)", nc,
                         NB_MAX_GENOME_CONNS);
        if (!(g = nb__genome_new(ni, no, nn + 2, nc + 4)))
            return nomem(c);
    }
    i = 0;
    cJSON_ArrayForEach(x, nodes)
    {
        nb_node_gene *n = &g->nodes[i];
        const cJSON *k;
        snprintf(w, sizeof w, "%s%snodes[%d]", where, *where ? "." : "", i);
        if (!cJSON_IsObject(x)) {
            s = cfail(c, NB_ERR_SCHEMA, w, "must be an object");
            goto fail;
        }
        if ((s = get_u32(c, x, w, "marker", &n->marker)) || (s = get_int(c, x, w, "born", 0, 2000000000, &n->born)))
            goto fail;
        k = member(x, "kind");
        if (!cJSON_IsString(k)) {
            s = cfail(c, NB_ERR_SCHEMA, w, "field \"kind\" must be one of \"bias\", \"input\", \"output\", \"hidden\"");
            goto fail;
        }
        if (!strcmp(k->valuestring, "bias")) n->kind = NB_NODE_BIAS;
        else if (!strcmp(k->valuestring, "input")) n->kind = NB_NODE_INPUT;
        else if (!strcmp(k->valuestring, "output")) n->kind = NB_NODE_OUTPUT;
        else if (!strcmp(k->valuestring, "hidden")) n->kind = NB_NODE_HIDDEN;
        else {
            s = cfail(c, NB_ERR_SCHEMA, w, "field \"kind\" = \"%.40s\" is not bias/input/output/hidden", k->valuestring);
            goto fail;
        }
        i++;
    }
    g->num_nodes = i;
    i = 0;
    cJSON_ArrayForEach(x, conns)
    {
        nb_conn_gene *cg = &g->conns[i];
        snprintf(w, sizeof w, "%s%sconns[%d]", where, *where ? "." : "", i);
        if (!cJSON_IsObject(x)) {
            s = cfail(c, NB_ERR_SCHEMA, w, "must be an object");
            goto fail;
        }
        if ((s = get_u32(c, x, w, "marker", &cg->marker)) || (s = get_u32(c, x, w, "from", &cg->from)) ||
            (s = get_u32(c, x, w, "to", &cg->to)) || (s = get_number(c, x, w, "weight", &cg->weight)) ||
            (s = get_int(c, x, w, "born", 0, 2000000000, &cg->born)))
            goto fail;
        i++;
    }
    g->num_conns = i;
    nb__genome_sort(g);
    if (nb__genome_index(g) != 0) {   /* a large genome's node lookups in O(1) (compiling, checking) */
        s = nomem(c);
        goto fail;
    }
    if ((s = nb__genome_check(g, inner, sizeof inner)) != NB_OK) {
        s = cfail(c, s, where, "%s", inner);
        goto fail;
    }
    *out = g;
    return NB_OK;
fail:
    nb_genome_destroy(g);
    return s;
}

static nb_status genome_from_text(const ctx *c, const char *json, nb_genome **out)
{
    cJSON *root;
    const cJSON *o;
    nb_status s;
    if (out)
        *out = NULL;
    if (!out)
        return cfail(c, NB_ERR_INVALID_ARG, "", "out is NULL");
    if ((s = parse(c, json, &root)) != NB_OK)
        return s;
    o = root;
    if (cJSON_IsObject(root) && cJSON_IsObject(member(root, "genome")) && !member(root, "nodes"))
        o = member(root, "genome");
    s = genome_from_tree(c, o, o == root ? "" : "genome", out);
    cJSON_Delete(root);
    return s;
}

static nb_status genome_text_v(const ctx *c, const char *json, void *out)
{
    return genome_from_text(c, json, (nb_genome **)out);
}

nb_status nb_genome_from_json(const char *json, nb_genome **out, char *msg, size_t msg_size)
{
    ctx c;
    c = make_ctx("genome JSON", msg, msg_size);
    return genome_from_text(&c, json, out);
}

nb_status nb_genome_save(const nb_genome *g, const char *path, char *msg, size_t msg_size)
{
    char *s = NULL;
    if (!path)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_genome_save: path is NULL");
    nb_status st = nb_genome_to_json(g, &s, msg, msg_size);   /* before s is read */
    return save_text(st, s, path, msg, msg_size);
}

nb_status nb_genome_load(const char *path, nb_genome **out, char *msg, size_t msg_size)
{
    if (out)
        *out = NULL;
    return load_file(path, genome_text_v, out, msg, msg_size);
}

/* ------------------------------------------------------------------ config */

static cJSON *config_fields_tree(const nb_neat_config *cfg)
{
    cJSON *o = cJSON_CreateObject();
    int i;
    if (!o)
        return NULL;
    for (i = 0; i < nb__config_num_fields; i++) {
        const nb_config_field *f = &nb__config_fields[i];
        const char *base = (const char *)cfg + f->offset;
        int bad = f->is_int ? add_num(o, f->name, *(const int *)(const void *)base)
                            : add_double(o, f->name, *(const double *)(const void *)base);
        if (bad) {
            cJSON_Delete(o);
            return NULL;
        }
    }
    return o;
}

/* Reads the fields present in o into a copy of *cfg; unknown fields are errors ("schema" and
 * "version" are allowed). Only the fields given are range-checked here. */
static nb_status config_from_fields(const ctx *c, const cJSON *o, const char *where, nb_neat_config *cfg)
{
    nb_neat_config tmp = *cfg;
    const cJSON *x;
    if (!cJSON_IsObject(o))
        return cfail(c, NB_ERR_SCHEMA, where, "the NEAT config must be a JSON object");
    cJSON_ArrayForEach(x, o)
    {
        int i, found = 0;
        if (!x->string)
            continue;
        if (!strcmp(x->string, "schema") || !strcmp(x->string, "version"))
            continue;
        /* a document without a "neat" section holds the NEAT fields at its top level, beside the
         * other sections a config document may have */
        if (!*where && (!strcmp(x->string, "about") || !strcmp(x->string, "trial")))
            continue;
        for (i = 0; i < nb__config_num_fields && !found; i++) {
            const nb_config_field *f = &nb__config_fields[i];
            char *base = (char *)&tmp + f->offset;
            nb_status s;
            double v = 0.0;
            if (strcmp(f->name, x->string) != 0)
                continue;
            found = 1;
            if (f->is_int) {
                if ((s = get_intr(c, o, where, f->name, f->lo, f->hi, &v)) != NB_OK)
                    return s;
                *(int *)(void *)base = (int)v;
            } else {
                if ((s = get_number(c, o, where, f->name, &v)) != NB_OK)
                    return s;
                if (v < f->lo || v > f->hi)
                    return cfail(c, NB_ERR_SCHEMA, where, "field \"%s\" = %.17g out of range [%.17g, %.17g]", f->name, v,
                                 f->lo, f->hi);
                *(double *)(void *)base = v;
            }
        }
        if (!found)
            return cfail(c, NB_ERR_SCHEMA, where, "unknown field \"%.60s\"", x->string);
    }
    *cfg = tmp;
    return NB_OK;
}

static nb_status config_from_text(const ctx *c, const char *json, nb_neat_config *cfg)
{
    cJSON *root;
    const cJSON *o, *sc;
    nb_status s;
    if (!cfg)
        return cfail(c, NB_ERR_INVALID_ARG, "", "cfg is NULL");
    if ((s = parse(c, json, &root)) != NB_OK)
        return s;
    o = root;
    if (!cJSON_IsObject(root)) {
        cJSON_Delete(root);
        return cfail(c, NB_ERR_SCHEMA, "", "the document must be a JSON object");
    }
    sc = member(root, "schema");
    if (sc && cJSON_IsString(sc) && !strcmp(sc->valuestring, "neatbiped.config") &&
        (s = check_header(c, root, "neatbiped.config", NB_CONFIG_SCHEMA_VERSION)) != NB_OK) {
        cJSON_Delete(root);
        return s;
    }
    if (member(root, "neat")) {
        o = member(root, "neat");
        s = config_from_fields(c, o, "neat", cfg);
    } else
        s = config_from_fields(c, o, "", cfg);
    cJSON_Delete(root);
    return s;
}

nb_status nb_neat_config_from_json(const char *json, nb_neat_config *cfg, char *msg, size_t msg_size)
{
    ctx c;
    c = make_ctx("config JSON", msg, msg_size);
    return config_from_text(&c, json, cfg);
}

nb_status nb_neat_config_to_json(const nb_neat_config *cfg, char **json, char *msg, size_t msg_size)
{
    ctx c;
    cJSON *o;
    c = make_ctx("nb_neat_config_to_json", msg, msg_size);
    if (json)
        *json = NULL;
    if (!cfg || !json)
        return cfail(&c, NB_ERR_INVALID_ARG, "", "cfg or json is NULL");
    {   /* JSON has no NaN or infinity: such a field would be written as text no reader takes back */
        int i;
        for (i = 0; i < nb__config_num_fields; i++) {
            const nb_config_field *f = &nb__config_fields[i];
            double v;
            if (f->is_int)
                continue;
            v = *(const double *)(const void *)((const char *)cfg + f->offset);
            if (!isfinite(v))
                return cfail(&c, NB_ERR_INVALID_ARG, "", "field \"%s\" = %g is not finite", f->name, v);
        }
    }
    if (!(o = cJSON_CreateObject()))
        return nomem(&c);
    if (add_str(o, "schema", "neatbiped.config") || add_num(o, "version", NB_CONFIG_SCHEMA_VERSION) ||
        add_item(o, "neat", config_fields_tree(cfg))) {
        cJSON_Delete(o);
        return nomem(&c);
    }
    return to_text(&c, o, json);
}

static nb_status config_text_v(const ctx *c, const char *json, void *out)
{
    return config_from_text(c, json, (nb_neat_config *)out);
}

nb_status nb_neat_config_load(const char *path, nb_neat_config *cfg, char *msg, size_t msg_size)
{
    return load_file(path, config_text_v, cfg, msg, msg_size);
}

/* ------------------------------------------------------------------ checkpoint */

static cJSON *u64_string(uint64_t v, int hex)
{
    char buf[32];
    if (hex)
        snprintf(buf, sizeof buf, "%016" PRIx64, v);
    else
        snprintf(buf, sizeof buf, "%" PRIu64, v);
    return cJSON_CreateString(buf);
}

static cJSON *pop_tree(const nb_pop *p)
{
    cJSON *o = cJSON_CreateObject(), *a;
    int i;
    if (!o)
        return NULL;
    if (add_str(o, "schema", "neatbiped.checkpoint") || add_num(o, "version", NB_CHECKPOINT_SCHEMA_VERSION) ||
        add_item(o, "config", config_fields_tree(&p->cfg)) || add_item(o, "seed", u64_string(p->seed, 0)))
        goto fail;
    if (add_item(o, "rng", a = cJSON_CreateArray()))
        goto fail;
    for (i = 0; i < 4; i++)
        if (push(a, u64_string(p->rng.s[i], 1)))
            goto fail;
    if (add_num(o, "generation", p->generation) || add_num(o, "next_node_marker", p->next_node_marker) ||
        add_num(o, "next_conn_marker", p->next_conn_marker) || add_num(o, "next_species_id", p->next_species_id) ||
        add_double(o, "threshold", p->threshold))
        goto fail;
    if (add_item(o, "genomes", a = cJSON_CreateArray()))
        goto fail;
    for (i = 0; i < p->size; i++)
        if (push(a, genome_tree(p->genomes[i])))
            goto fail;
    if (add_item(o, "fitness", a = cJSON_CreateArray()))
        goto fail;
    for (i = 0; i < p->size; i++)
        if (push(a, p->fit_set[i] ? make_double(p->fitness[i]) : cJSON_CreateNull()))
            goto fail;
    if (add_item(o, "species_of", a = cJSON_CreateArray()))
        goto fail;
    for (i = 0; i < p->size; i++)
        if (push(a, cJSON_CreateNumber(p->species_of[i])))
            goto fail;
    if (add_item(o, "species", a = cJSON_CreateArray()))
        goto fail;
    for (i = 0; i < p->num_species; i++) {
        const nb_species *s = &p->species[i];
        cJSON *x = cJSON_CreateObject();
        if (push(a, x) || add_num(x, "id", s->id) || add_num(x, "created", s->created) ||
            add_double(x, "best_fitness", s->best_fitness) || add_num(x, "last_improved", s->last_improved) ||
            add_item(x, "rep", genome_tree(s->rep)))
            goto fail;
    }
    if (p->best) {
        if (add_item(o, "best", genome_tree(p->best)) || add_double(o, "best_fitness", p->best_fitness))
            goto fail;
    } else if (add_item(o, "best", cJSON_CreateNull()))
        goto fail;
    if (p->has_stats) {
        cJSON *x = cJSON_CreateObject();
        if (add_item(o, "stats", x) || add_num(x, "generation", p->stats.generation) ||
            add_double(x, "best_fitness", p->stats.best_fitness) || add_double(x, "mean_fitness", p->stats.mean_fitness) ||
            add_num(x, "num_species", p->stats.num_species) || add_double(x, "compat_threshold", p->stats.compat_threshold) ||
            add_double(x, "mean_nodes", p->stats.mean_nodes) || add_double(x, "mean_conns", p->stats.mean_conns) ||
            add_num(x, "champion", p->stats.champion))
            goto fail;
    } else if (add_item(o, "stats", cJSON_CreateNull()))
        goto fail;
    return o;
fail:
    cJSON_Delete(o);
    return NULL;
}

nb_status nb_pop_to_json(const nb_pop *p, char **json, char *msg, size_t msg_size)
{
    ctx c;
    cJSON *t;
    c = make_ctx("nb_pop_to_json", msg, msg_size);
    if (json)
        *json = NULL;
    if (!p || !json)
        return cfail(&c, NB_ERR_INVALID_ARG, "", "population or json is NULL");
    if (!(t = pop_tree(p)))
        return nomem(&c);
    return to_text(&c, t, json);
}

static nb_status genome_matches(const ctx *c, const nb_genome *g, const nb_pop *p, const char *where)
{
    int i;
    if (g->num_inputs != p->cfg.num_inputs || g->num_outputs != p->cfg.num_outputs)
        return cfail(c, NB_ERR_SCHEMA, where, "genome has %d inputs / %d outputs, the config %d / %d", g->num_inputs,
                     g->num_outputs, p->cfg.num_inputs, p->cfg.num_outputs);
    for (i = 0; i < g->num_nodes; i++)
        if (g->nodes[i].marker >= p->next_node_marker)
            return cfail(c, NB_ERR_SCHEMA, where, "node marker %lu >= next_node_marker %lu", (unsigned long)g->nodes[i].marker,
                         (unsigned long)p->next_node_marker);
    for (i = 0; i < g->num_conns; i++)
        if (g->conns[i].marker >= p->next_conn_marker)
            return cfail(c, NB_ERR_SCHEMA, where, "connection marker %lu >= next_conn_marker %lu",
                         (unsigned long)g->conns[i].marker, (unsigned long)p->next_conn_marker);
    return NB_OK;
}

static nb_status pop_from_tree(const ctx *c, const cJSON *o, nb_pop **out)
{
    nb_status s;
    nb_neat_config cfg;
    nb_pop *p = NULL;
    const cJSON *a, *x;
    int i, n;
    char w[64], inner[MSG_MAX];
    if ((s = check_header(c, o, "neatbiped.checkpoint", NB_CHECKPOINT_SCHEMA_VERSION)) != NB_OK)
        return s;
    nb_neat_config_default(&cfg);
    if ((s = config_from_fields(c, member(o, "config"), "config", &cfg)) != NB_OK)
        return s;
    if (nb_neat_config_validate(&cfg, inner, sizeof inner) != NB_OK)
        return cfail(c, NB_ERR_SCHEMA, "config", "%s", inner);
    n = cfg.pop_size;
    if (!(p = nb__pop_alloc(n)))
        return nomem(c);
    p->cfg = cfg;
    if ((s = get_u64str(c, o, "", "seed", 0, &p->seed)))
        goto fail;
    a = member(o, "rng");
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != 4) {
        s = cfail(c, NB_ERR_SCHEMA, "", "field \"rng\" must be an array of 4 hexadecimal strings");
        goto fail;
    }
    i = 0;
    cJSON_ArrayForEach(x, a)
    {
        if (!cJSON_IsString(x)) {
            s = cfail(c, NB_ERR_SCHEMA, "", "rng[%d] must be a hexadecimal string", i);
            goto fail;
        }
        {
            const char *q = x->valuestring;
            uint64_t v = 0;
            int nd = 0;
            for (; *q; q++, nd++) {
                int d = (*q >= '0' && *q <= '9') ? *q - '0' : (*q >= 'a' && *q <= 'f') ? *q - 'a' + 10
                        : (*q >= 'A' && *q <= 'F') ? *q - 'A' + 10 : -1;
                if (d < 0 || nd >= 16) {
                    s = cfail(c, NB_ERR_SCHEMA, "", "rng[%d] = \"%.40s\" is not a 64-bit hexadecimal number", i, x->valuestring);
                    goto fail;
                }
                v = v * 16 + (uint64_t)d;
            }
            if (nd == 0) {
                s = cfail(c, NB_ERR_SCHEMA, "", "rng[%d] is empty", i);
                goto fail;
            }
            p->rng.s[i] = v;
        }
        i++;
    }
    if (!(p->rng.s[0] | p->rng.s[1] | p->rng.s[2] | p->rng.s[3])) {
        s = cfail(c, NB_ERR_SCHEMA, "", "field \"rng\" is all zero (not a valid xoshiro256** state)");
        goto fail;
    }
    if ((s = get_int(c, o, "", "generation", 0, 2000000000, &p->generation)) ||
        (s = get_u32(c, o, "", "next_node_marker", &p->next_node_marker)) ||
        (s = get_u32(c, o, "", "next_conn_marker", &p->next_conn_marker)) ||
        (s = get_int(c, o, "", "next_species_id", 0, 2000000000, &p->next_species_id)) ||
        (s = get_number(c, o, "", "threshold", &p->threshold)))
        goto fail;
    if (!(p->threshold > 0.0)) {
        s = cfail(c, NB_ERR_SCHEMA, "", "field \"threshold\" = %.17g must be > 0", p->threshold);
        goto fail;
    }
    a = member(o, "genomes");
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != n) {
        s = cfail(c, NB_ERR_SCHEMA, "", "field \"genomes\" must be an array of pop_size = %d genomes", n);
        goto fail;
    }
    i = 0;
    cJSON_ArrayForEach(x, a)
    {
        snprintf(w, sizeof w, "genomes[%d]", i);
        if ((s = genome_from_tree(c, x, w, &p->genomes[i])) || (s = genome_matches(c, p->genomes[i], p, w)))
            goto fail;
        i++;
    }
    a = member(o, "fitness");
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != n) {
        s = cfail(c, NB_ERR_SCHEMA, "", "field \"fitness\" must be an array of %d numbers or nulls", n);
        goto fail;
    }
    i = 0;
    cJSON_ArrayForEach(x, a)
    {
        if (cJSON_IsNull(x))
            p->fit_set[i] = 0;
        else if (cJSON_IsNumber(x) && isfinite(x->valuedouble) && x->valuedouble >= 0.0) {
            p->fitness[i] = x->valuedouble;
            p->fit_set[i] = 1;
        } else {
            s = cfail(c, NB_ERR_SCHEMA, "", "fitness[%d] must be a finite number >= 0 or null", i);
            goto fail;
        }
        i++;
    }
    a = member(o, "species");
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) < 1) {
        s = cfail(c, NB_ERR_SCHEMA, "", "field \"species\" must be a non-empty array");
        goto fail;
    }
    p->species = (nb_species *)calloc((size_t)cJSON_GetArraySize(a), sizeof *p->species);
    if (!p->species) {
        s = nomem(c);
        goto fail;
    }
    i = 0;
    cJSON_ArrayForEach(x, a)
    {
        nb_species *sp = &p->species[i];
        snprintf(w, sizeof w, "species[%d]", i);
        if (!cJSON_IsObject(x)) {
            s = cfail(c, NB_ERR_SCHEMA, w, "must be an object");
            goto fail;
        }
        p->num_species = i + 1; /* so a failure frees this slot's rep */
        if ((s = get_int(c, x, w, "id", 0, p->next_species_id - 1, &sp->id)) ||
            (s = get_int(c, x, w, "created", 0, p->generation, &sp->created)) ||
            (s = get_number(c, x, w, "best_fitness", &sp->best_fitness)) ||
            (s = get_int(c, x, w, "last_improved", 0, p->generation, &sp->last_improved)))
            goto fail;
        if (i > 0 && sp->id <= p->species[i - 1].id) {
            s = cfail(c, NB_ERR_SCHEMA, w, "species ids must be increasing (id %d after %d)", sp->id, p->species[i - 1].id);
            goto fail;
        }
        {
            char w2[80];
            snprintf(w2, sizeof w2, "%s.rep", w);
            if ((s = genome_from_tree(c, member(x, "rep"), w2, &sp->rep)) || (s = genome_matches(c, sp->rep, p, w2)))
                goto fail;
        }
        i++;
    }
    a = member(o, "species_of");
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != n) {
        s = cfail(c, NB_ERR_SCHEMA, "", "field \"species_of\" must be an array of %d species ids", n);
        goto fail;
    }
    i = 0;
    cJSON_ArrayForEach(x, a)
    {
        int j, ok = 0;
        if (cJSON_IsNumber(x) && x->valuedouble == floor(x->valuedouble))
            for (j = 0; j < p->num_species && !ok; j++)
                ok = (double)p->species[j].id == x->valuedouble;
        if (!ok) {
            s = cfail(c, NB_ERR_SCHEMA, "", "species_of[%d] is not the id of a listed species", i);
            goto fail;
        }
        p->species_of[i] = (int)x->valuedouble;
        i++;
    }
    /* every listed species must have a member: nb_pop_advance reads each species' best member */
    for (i = 0; i < p->num_species; i++) {
        int j, used = 0;
        for (j = 0; j < n && !used; j++)
            used = p->species_of[j] == p->species[i].id;
        if (!used) {
            s = cfail(c, NB_ERR_SCHEMA, "", "species[%d] (id %d) has no member in species_of", i, p->species[i].id);
            goto fail;
        }
    }
    x = member(o, "best");
    if (x && !cJSON_IsNull(x)) {
        if ((s = genome_from_tree(c, x, "best", &p->best)) || (s = genome_matches(c, p->best, p, "best")) ||
            (s = get_number(c, o, "", "best_fitness", &p->best_fitness)))
            goto fail;
    } else
        p->best_fitness = -1.0;
    x = member(o, "stats");
    if (x && !cJSON_IsNull(x)) {
        if ((s = get_int(c, x, "stats", "generation", 0, 2000000000, &p->stats.generation)) ||
            (s = get_number(c, x, "stats", "best_fitness", &p->stats.best_fitness)) ||
            (s = get_number(c, x, "stats", "mean_fitness", &p->stats.mean_fitness)) ||
            (s = get_int(c, x, "stats", "num_species", 0, 2000000000, &p->stats.num_species)) ||
            (s = get_number(c, x, "stats", "compat_threshold", &p->stats.compat_threshold)) ||
            (s = get_number(c, x, "stats", "mean_nodes", &p->stats.mean_nodes)) ||
            (s = get_number(c, x, "stats", "mean_conns", &p->stats.mean_conns)))
            goto fail;
        /* "champion" came later: -1 (unknown) in a checkpoint written before it */
        p->stats.champion = -1;
        if (member(x, "champion") && (s = get_int(c, x, "stats", "champion", 0, n - 1, &p->stats.champion)))
            goto fail;
        p->has_stats = 1;
    }
    *out = p;
    return NB_OK;
fail:
    nb__pop_free(p);
    return s;
}

static nb_status pop_from_text(const ctx *c, const char *json, nb_pop **out)
{
    cJSON *root;
    nb_status s;
    if (out)
        *out = NULL;
    if (!out)
        return cfail(c, NB_ERR_INVALID_ARG, "", "out is NULL");
    if ((s = parse(c, json, &root)) != NB_OK)
        return s;
    s = pop_from_tree(c, root, out);
    cJSON_Delete(root);
    return s;
}

static nb_status pop_text_v(const ctx *c, const char *json, void *out)
{
    return pop_from_text(c, json, (nb_pop **)out);
}

nb_status nb_pop_from_json(const char *json, nb_pop **out, char *msg, size_t msg_size)
{
    ctx c;
    c = make_ctx("checkpoint JSON", msg, msg_size);
    return pop_from_text(&c, json, out);
}

nb_status nb_pop_save(const nb_pop *p, const char *path, char *msg, size_t msg_size)
{
    char *s = NULL;
    if (!path)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_pop_save: path is NULL");
    nb_status st = nb_pop_to_json(p, &s, msg, msg_size);   /* before s is read */
    return save_text(st, s, path, msg, msg_size);
}

nb_status nb_pop_load(const char *path, nb_pop **out, char *msg, size_t msg_size)
{
    if (out)
        *out = NULL;
    return load_file(path, pop_text_v, out, msg, msg_size);
}
