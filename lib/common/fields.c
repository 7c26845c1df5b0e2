/* Configuration tables (nb_internal.h): one description of a settings struct's fields drives its
 * defaults, its range checks and its JSON, for nb_neat_config (lib/neat/config.c), nb_trial_config
 * (lib/trial/trial.c) and nb_biped_config (lib/biped/biped_config.c). */
#include "nb_internal.h"

#include <cjson/cJSON.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double *dbl_at(void *base, const nb__field *f) { return (double *)(void *)((char *)base + f->offset); }
static int *int_at(void *base, const nb__field *f) { return (int *)(void *)((char *)base + f->offset); }
static double get(const void *base, const nb__field *f)
{
    const char *p = (const char *)base + f->offset;
    return f->type == NB__FIELD_DOUBLE ? *(const double *)(const void *)p : (double)*(const int *)(const void *)p;
}

void nb__fields_default(const nb__field *f, int n, void *base, int v1)
{
    int i;
    for (i = 0; i < n; i++) {
        double v = v1 ? f[i].def_v1 : f[i].def;
        if (f[i].type == NB__FIELD_DOUBLE) *dbl_at(base, &f[i]) = v;
        else *int_at(base, &f[i]) = (int)v;
    }
}

static int in_range(const nb__field *f, double v)
{
    if (!isfinite(v) || v < f->lo || v > f->hi) return 0;
    if ((f->open & NB__LO_OPEN) && v == f->lo) return 0;
    if ((f->open & NB__HI_OPEN) && v == f->hi) return 0;
    return f->type != NB__FIELD_ENUM || (f->enum_name && f->enum_name((int)v) != NULL);
}

/* v in the fewest digits that read back to it (15, else 17); "inf" for the largest double, the
 * upper end of a range that only asks for a finite value. */
static const char *shortest(double v, char *buf, size_t size)
{
    if (v >= DBL_MAX) return "inf";
    snprintf(buf, size, "%.15g", v);
    if (strtod(buf, NULL) != v) snprintf(buf, size, "%.17g", v);
    return buf;
}

/* "[lo, hi]", "(lo, hi]", ... into buf */
static const char *range_text(const nb__field *f, char *buf, size_t size)
{
    char lo[32], hi[32];
    snprintf(buf, size, "%c%s, %s%c", f->open & NB__LO_OPEN ? '(' : '[', shortest(f->lo, lo, sizeof lo),
             shortest(f->hi, hi, sizeof hi), f->open & NB__HI_OPEN || f->hi >= DBL_MAX ? ')' : ']');
    return buf;
}

/* The names an enum field takes, quoted and comma-separated. */
static const char *enum_names(const nb__field *f, char *buf, size_t size)
{
    int v;
    size_t k = 0;
    buf[0] = '\0';
    for (v = (int)f->lo; v <= (int)f->hi && k + 1 < size; v++) {
        const char *nm = f->enum_name(v);
        if (nm) k += (size_t)snprintf(buf + k, size - k, "%s\"%s\"", k ? ", " : "", nm);
    }
    return buf;
}

nb_status nb__fields_validate(const nb__field *f, int n, const void *base, const char *what, char *msg, size_t msg_size)
{
    int i;
    char r[128];
    for (i = 0; i < n; i++) {
        double v = get(base, &f[i]);
        if (in_range(&f[i], v)) continue;
        if (f[i].type == NB__FIELD_ENUM)
            return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "%s%s = %.17g is none of %s", what, f[i].name, v,
                           enum_names(&f[i], r, sizeof r));
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "%s%s = %.17g out of range %s", what, f[i].name, v,
                       range_text(&f[i], r, sizeof r));
    }
    return NB_OK;
}

const nb__field *nb__fields_find(const nb__field *f, int n, const char *name)
{
    int i;
    for (i = 0; i < n; i++)
        if (strcmp(f[i].name, name) == 0) return &f[i];
    return NULL;
}

nb_status nb__fields_read(const nb__jctx *c, const cJSON *o, const char *where, const nb__field *f, int n, void *base,
                          const char *const *skip)
{
    const cJSON *x;
    char r[128];
    if (!cJSON_IsObject(o))
        return nb__jfail(c, NB_ERR_SCHEMA, where, "expected an object");
    cJSON_ArrayForEach(x, o) {
        const nb__field *fd;
        const char *const *sk;
        double v = 0.0;
        nb_status s;
        int skipped = 0;
        if (!x->string) continue;
        for (sk = skip; sk && *sk && !skipped; sk++) skipped = strcmp(*sk, x->string) == 0;
        if (skipped) continue;
        if (!(fd = nb__fields_find(f, n, x->string)))
            return nb__jfail(c, NB_ERR_SCHEMA, where, "unknown field \"%.60s\"", x->string);
        switch (fd->type) {
        case NB__FIELD_DOUBLE:
            if ((s = nb__jnumber(c, o, where, fd->name, &v)) != NB_OK) return s;
            if (!in_range(fd, v))
                return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"%s\" = %.17g out of range %s", fd->name, v,
                                 range_text(fd, r, sizeof r));
            *dbl_at(base, fd) = v;
            break;
        case NB__FIELD_INT:
            if ((s = nb__jwhole(c, o, where, fd->name, fd->lo, fd->hi, &v)) != NB_OK) return s;
            if (!in_range(fd, v))   /* an open end */
                return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"%s\" = %.17g out of range %s", fd->name, v,
                                 range_text(fd, r, sizeof r));
            *int_at(base, fd) = (int)v;
            break;
        case NB__FIELD_BOOL:
            if (!cJSON_IsBool(x))
                return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"%s\" must be true or false", fd->name);
            *int_at(base, fd) = cJSON_IsTrue(x) ? 1 : 0;
            break;
        case NB__FIELD_ENUM: {
            int e, found = 0;
            for (e = (int)fd->lo; cJSON_IsString(x) && e <= (int)fd->hi && !found; e++) {
                const char *nm = fd->enum_name(e);
                if (nm && strcmp(nm, x->valuestring) == 0) {
                    *int_at(base, fd) = e;
                    found = 1;
                }
            }
            if (!found)
                return nb__jfail(c, NB_ERR_SCHEMA, where, "field \"%s\" must be one of %s", fd->name,
                                 enum_names(fd, r, sizeof r));
            break;
        }
        }
    }
    return NB_OK;
}

int nb__fields_write(cJSON *o, const nb__field *f, int n, const void *base)
{
    int i;
    for (i = 0; i < n; i++) {
        double v = get(base, &f[i]);
        cJSON *x = NULL;
        switch (f[i].type) {
        case NB__FIELD_DOUBLE: x = nb__json_double(v); break;
        case NB__FIELD_INT: x = nb__json_double(v); break;   /* a whole number: the same digits as %d */
        case NB__FIELD_BOOL: x = cJSON_CreateBool(v != 0); break;
        case NB__FIELD_ENUM: {
            const char *nm = f[i].enum_name ? f[i].enum_name((int)v) : NULL;
            x = nm ? cJSON_CreateString(nm) : NULL;
            break;
        }
        }
        if (nb__json_add_item(o, f[i].name, x)) return -1;
    }
    return 0;
}
