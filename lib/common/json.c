/* The library's JSON toolkit (declared in nb_internal.h), on the system cJSON: files (bounded
 * reads, atomic writes), parsing with line and column, exact doubles, members read with messages
 * that name the text, the place and the field. Every part's documents are built on it: lib/io
 * (genome, NEAT config, population, champion, run checkpoint), lib/trial (trial settings), and the
 * configuration tables of fields.c.
 *
 * Doubles are written with "%.17g" (cJSON's own printer accepts 15 digits when they compare equal
 * within an epsilon, which does not round-trip) and read with strtod, so every double round-trips
 * bit for bit (-0.0 is read back as -0.0 too, since strtod keeps the sign). The decimal point is
 * always '.', whatever the locale. Parse errors are located from cJSON_ParseWithLengthOpts' end
 * pointer, never from the global cJSON_GetErrorPtr. */
#include "neatbiped/io.h"
#include "nb_internal.h"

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


nb_status nb__jfail(const nb__jctx *c, nb_status s, const char *where, const char *fmt, ...)
{
    char body[MSG_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(body, sizeof body, fmt, ap);
    va_end(ap);
    return nb_fail(c->msg, c->msg_size, s, "%s: %s%s%s", c->src, where ? where : "", where && *where ? ": " : "", body);
}

nb_status nb__jnomem(const nb__jctx *c) { return nb__jfail(c, NB_ERR_NOMEM, "", "out of memory"); }

nb__jctx nb__jctx_make(const char *src, char *msg, size_t msg_size)
{
    nb__jctx c;
    c.src = src;
    c.msg = msg;
    c.msg_size = msg_size;
    return c;
}

nb_status nb__json_read_file(const char *path, char **text, char *msg, size_t msg_size)
{
    size_t len = 0;
    nb_status s = nb_file_read(path, text, &len, msg, msg_size);
    if (s == NB_OK && strlen(*text) != len) {   /* the parser would stop there and ignore the rest */
        nb__jctx c = nb__jctx_make(path, msg, msg_size);
        s = nb__jfail(&c, NB_ERR_PARSE, "", "a NUL byte at offset %zu: not a JSON text", strlen(*text));
        nb_free(*text);
        *text = NULL;
    }
    return s;
}

nb_status nb__json_load_file(const char *path, nb__json_from_text_fn parse_text, void *out, char *msg, size_t msg_size)
{
    char *text;
    nb__jctx c = nb__jctx_make(path, msg, msg_size);
    nb_status st = nb__json_read_file(path, &text, msg, msg_size);
    if (st != NB_OK)
        return st;
    st = parse_text(&c, text, out);
    nb_free(text);
    return st;
}

/* The end of every *_save: text s (owned, from a *_to_json that returned st) written atomically. */
nb_status nb__json_save_text(nb_status st, char *s, const char *path, char *msg, size_t msg_size)
{
    if (st == NB_OK)
        st = nb_file_write_atomic(path, s, strlen(s), msg, msg_size);
    nb_free(s);
    return st;
}

/* A double as a raw JSON number: %.17g with '.' as the decimal point whatever the locale. */
cJSON *nb__json_raw_double(double v)
{
    char buf[40];
    char *q;
    snprintf(buf, sizeof buf, "%.17g", v);
    for (q = buf; *q; q++)
        if (!((*q >= '0' && *q <= '9') || *q == '-' || *q == '+' || *q == 'e' || *q == 'E'))
            *q = '.';
    return cJSON_CreateRaw(buf);
}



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

nb_status nb__jto_text(const nb__jctx *c, cJSON *root, char **json)
{
    char *s = nb__json_print(root);
    cJSON_Delete(root);
    if (!s)
        return nb__jnomem(c);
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

nb_status nb__jparse(const nb__jctx *c, const char *text, cJSON **out)
{
    const char *end = NULL;
    cJSON *root;
    size_t len;
    *out = NULL;
    if (!text)
        return nb__jfail(c, NB_ERR_INVALID_ARG, "", "JSON text is NULL");
    len = strlen(text);
    g_alloc_failed = 0;
    root = cJSON_ParseWithLengthOpts(text, len + 1, &end, 1);
    if (!root && g_alloc_failed)
        return nb__jnomem(c);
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
            return nb__jfail(c, NB_ERR_PARSE, "", "JSON nested deeper than %d levels at line %ld column %ld (the reader's limit)",
                         CJSON_NESTING_LIMIT, line, col);
        if (off >= len)
            return nb__jfail(c, NB_ERR_PARSE, "", "malformed or truncated JSON: unexpected end at line %ld column %ld", line, col);
        return nb__jfail(c, NB_ERR_PARSE, "", "malformed JSON at line %ld column %ld (near '%.12s')", line, col, end);
    }
    {
        char where[256] = "";
        const char *name = NULL;
        int r = nb__json_duplicate_member(root, where, sizeof where, &name);
        if (r != 0) {
            nb_status s = r < 0 ? nb__jnomem(c)
                                : nb__jfail(c, NB_ERR_PARSE, where, "duplicate member \"%.60s\" (a name may appear once in an object)",
                                        name);
            cJSON_Delete(root);   /* after the message: name points into it */
            return s;
        }
    }
    *out = root;
    return NB_OK;
}

static const cJSON *member(const cJSON *o, const char *name) { return cJSON_GetObjectItemCaseSensitive(o, name); }

nb_status nb__jnumber(const nb__jctx *c, const cJSON *o, const char *where, const char *name, double *out)
{
    const cJSON *x = member(o, name);
    if (!x)
        return nb__jfail(c, NB_ERR_SCHEMA, where, "missing field \"%s\"", name);
    if (!cJSON_IsNumber(x))
        return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"%s\" must be a number", name);
    if (!isfinite(x->valuedouble))
        return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"%s\" is not finite", name);
    *out = x->valuedouble;
    return NB_OK;
}

nb_status nb__jwhole(const nb__jctx *c, const cJSON *o, const char *where, const char *name, double lo, double hi,
                          double *out)
{
    double v = 0.0;
    nb_status s = nb__jnumber(c, o, where, name, &v);
    if (s != NB_OK)
        return s;
    if (v != floor(v))
        return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"%s\" = %.17g must be an integer", name, v);
    if (v < lo || v > hi)
        return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"%s\" = %.17g out of range [%.17g, %.17g]", name, v, lo, hi);
    *out = v;
    return NB_OK;
}



nb_status nb__ju64(const nb__jctx *c, const cJSON *o, const char *where, const char *name, int hex, uint64_t *out)
{
    const cJSON *x = member(o, name);
    const char *s;
    uint64_t v = 0;
    int nd = 0;
    if (!x)
        return nb__jfail(c, NB_ERR_SCHEMA, where, "missing field \"%s\"", name);
    if (!cJSON_IsString(x))
        return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"%s\" must be a string holding a 64-bit %s number", name,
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
            return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"%s\" = \"%.40s\" is not a %s number", name, x->valuestring,
                         hex ? "hexadecimal" : "decimal");
        if (hex) {
            if (nd >= 16)
                return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"%s\" = \"%.40s\" exceeds 64 bits", name, x->valuestring);
            v = v * 16 + (uint64_t)d;
        } else {
            if (v > (UINT64_MAX - (uint64_t)d) / 10)
                return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"%s\" = \"%.40s\" exceeds 64 bits", name, x->valuestring);
            v = v * 10 + (uint64_t)d;
        }
    }
    if (nd == 0)
        return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"%s\" is an empty string", name);
    *out = v;
    return NB_OK;
}

nb_status nb__jheader(const nb__jctx *c, const cJSON *o, const char *schema, int version)
{
    const cJSON *s, *v;
    if (!cJSON_IsObject(o))
        return nb__jfail(c, NB_ERR_SCHEMA, "", "the document must be a JSON object");
    s = member(o, "schema");
    if (!s)
        return nb__jfail(c, NB_ERR_SCHEMA, "", "missing field \"schema\" (expected \"%s\")", schema);
    if (!cJSON_IsString(s) || strcmp(s->valuestring, schema) != 0)
        return nb__jfail(c, NB_ERR_SCHEMA, "", "field \"schema\" must be \"%s\"", schema);
    v = member(o, "version");
    if (!v || !cJSON_IsNumber(v))
        return nb__jfail(c, NB_ERR_SCHEMA, "", "missing or non-numeric field \"version\"");
    if (v->valuedouble != (double)version)
        return nb__jfail(c, NB_ERR_VERSION, "", "field \"version\" = %.17g: this library reads version %d", v->valuedouble,
                     version);
    return NB_OK;
}

/* ------------------------------------------------------------------ toolkit for lib/io */

nb_status nb__json_parse(const char *src, const char *text, cJSON **out, char *msg, size_t msg_size)
{
    nb__jctx c = nb__jctx_make(src, msg, msg_size);
    return nb__jparse(&c, text, out);
}

nb_status nb__json_fail(const char *src, const char *where, nb_status s, char *msg, size_t msg_size, const char *fmt, ...)
{
    char body[MSG_MAX];
    va_list ap;
    nb__jctx c = nb__jctx_make(src, msg, msg_size);
    va_start(ap, fmt);
    vsnprintf(body, sizeof body, fmt, ap);
    va_end(ap);
    return nb__jfail(&c, s, where, "%s", body);
}

nb_status nb__json_get_number(const char *src, const cJSON *o, const char *where, const char *name, double lo, double hi,
                              int whole, double *out, char *msg, size_t msg_size)
{
    nb__jctx c = nb__jctx_make(src, msg, msg_size);
    double v = 0.0;
    nb_status s;
    if (whole)
        return nb__jwhole(&c, o, where, name, lo, hi, out);
    if ((s = nb__jnumber(&c, o, where, name, &v)) != NB_OK)
        return s;
    if (v < lo || v > hi)
        return nb__jfail(&c, NB_ERR_SCHEMA, where, "field \"%s\" = %.17g out of range [%.17g, %.17g]", name, v, lo, hi);
    *out = v;
    return NB_OK;
}

nb_status nb__json_get_u64(const char *src, const cJSON *o, const char *where, const char *name, uint64_t *out,
                           char *msg, size_t msg_size)
{
    nb__jctx c = nb__jctx_make(src, msg, msg_size);
    return nb__ju64(&c, o, where, name, 0, out);
}

cJSON *nb__json_double(double v)
{
    return isfinite(v) ? nb__json_raw_double(v) : NULL;
}

