/* Private helpers shared by all parts of the library. Not installed. */
#ifndef NB_INTERNAL_H
#define NB_INTERNAL_H

#include "neatbiped/common.h"

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__)
#  define NB_PRINTF(a, b) __attribute__((format(printf, a, b)))
#  define NB_HIDDEN __attribute__((visibility("hidden")))
#else
#  define NB_PRINTF(a, b)
#  define NB_HIDDEN
#endif

/* Writes a formatted message into msg (if non-NULL) and returns s. */
/* The standing pose in controller output units (7 values, nb_ctrl order): where the output filter
 * starts (lib/trial/controller.c); the C export writes the same values. */
NB_HIDDEN const double *nb__controller_pose01(void);
NB_HIDDEN nb_status nb_fail(char *msg, size_t msg_size, nb_status s, const char *fmt, ...) NB_PRINTF(4, 5);

/* Data files compiled into the library (see tools/embed.c); NULL if no such file. */
NB_HIDDEN const char *nb_embedded_find(const char *name, size_t *len);

/* The "C" numeric locale for the calling thread between enter and leave (see c_numeric.c). */
typedef struct nb_c_numeric { void *old, *c; } nb_c_numeric;
NB_HIDDEN void nb_c_numeric_enter(nb_c_numeric *s);
NB_HIDDEN void nb_c_numeric_leave(nb_c_numeric *s);

/* ------------------------------------------------------------------ the JSON toolkit
 * lib/common/json.c: files, parsing, exact doubles and messages for every document reader and writer
 * of the library (lib/io: genome, NEAT config, population, champion, checkpoint; lib/trial: trial
 * settings). A message reads "src: where: what": src names the text (a file name, "genome JSON",
 * "trial config"), where the place in it ("" for the document, "provenance", "trial.biped").
 * cJSON is included as <cjson/cJSON.h> everywhere. */
struct cJSON;
typedef struct nb__jctx {
    const char *src;   /* a file name, or the kind of text ("config JSON") */
    char *msg;
    size_t msg_size;
} nb__jctx;
NB_HIDDEN nb__jctx nb__jctx_make(const char *src, char *msg, size_t msg_size);
/* A formatted error "src: where: ..." (where "" or NULL: "src: ..."); returns s. */
NB_HIDDEN nb_status nb__jfail(const nb__jctx *c, nb_status s, const char *where, const char *fmt, ...) NB_PRINTF(4, 5);
NB_HIDDEN nb_status nb__jnomem(const nb__jctx *c);
/* Parses text as one JSON value, nothing after it (messages with line and column; nesting deeper than
 * cJSON reads named; duplicate members refused, naming where). */
NB_HIDDEN nb_status nb__jparse(const nb__jctx *c, const char *text, struct cJSON **out);
/* Member name of o: a finite number; a whole number in [lo, hi]; a string of 64-bit decimal (or hex)
 * digits. A missing member is an error (test for it first when it is optional). */
NB_HIDDEN nb_status nb__jnumber(const nb__jctx *c, const struct cJSON *o, const char *where, const char *name, double *out);
NB_HIDDEN nb_status nb__jwhole(const nb__jctx *c, const struct cJSON *o, const char *where, const char *name, double lo,
                               double hi, double *out);
NB_HIDDEN nb_status nb__ju64(const nb__jctx *c, const struct cJSON *o, const char *where, const char *name, int hex,
                             uint64_t *out);
/* o is an object with "schema" = schema and "version" = version. */
NB_HIDDEN nb_status nb__jheader(const nb__jctx *c, const struct cJSON *o, const char *schema, int version);
/* Prints root (then deletes it) into *json (nb_free); out of memory reported. */
NB_HIDDEN nb_status nb__jto_text(const nb__jctx *c, struct cJSON *root, char **json);
/* A document file's text (nb_file_read; a NUL byte inside is refused: the parser would stop there). */
NB_HIDDEN nb_status nb__json_read_file(const char *path, char **text, char *msg, size_t msg_size);
/* Every *_load: that text given to parse_text with src = path. */
typedef nb_status (*nb__json_from_text_fn)(const nb__jctx *c, const char *json, void *out);
NB_HIDDEN nb_status nb__json_load_file(const char *path, nb__json_from_text_fn parse_text, void *out, char *msg,
                                       size_t msg_size);
/* The end of every *_save: text s (owned, from a *_to_json that returned st) written atomically. */
NB_HIDDEN nb_status nb__json_save_text(nb_status st, char *s, const char *path, char *msg, size_t msg_size);

/* cJSON_PrintUnformatted(item) copied into memory of our own malloc (nb_free releases it), so
 * text handed to a caller never depends on the process's cJSON hooks; NULL if out of memory. */
NB_HIDDEN char *nb__json_print(const struct cJSON *item);
/* The same toolkit with src and the message buffer as arguments (lib/io/document.c). */
NB_HIDDEN nb_status nb__json_parse(const char *src, const char *text, struct cJSON **out, char *msg, size_t msg_size);
NB_HIDDEN nb_status nb__json_fail(const char *src, const char *where, nb_status s, char *msg, size_t msg_size,
                                  const char *fmt, ...) NB_PRINTF(6, 7);
/* Member name of o as a finite number in [lo, hi] (a whole number if whole). */
NB_HIDDEN nb_status nb__json_get_number(const char *src, const struct cJSON *o, const char *where, const char *name,
                                        double lo, double hi, int whole, double *out, char *msg, size_t msg_size);
NB_HIDDEN nb_status nb__json_get_u64(const char *src, const struct cJSON *o, const char *where, const char *name,
                                     uint64_t *out, char *msg, size_t msg_size);
/* Adds x to object o as member name; on failure (x NULL, or out of memory) x is freed and -1
 * returned, else 0 (every JSON writer of the library uses it). */
NB_HIDDEN int nb__json_add_item(struct cJSON *o, const char *name, struct cJSON *x);
/* A double as a raw JSON number that reads back to the same bits (%.17g, '.' whatever the locale);
 * nb__json_double: NULL if v is not finite (JSON has no NaN or infinity) or out of memory. */
NB_HIDDEN struct cJSON *nb__json_double(double v);
NB_HIDDEN struct cJSON *nb__json_raw_double(double v);

/* Two members of one object with the same name, anywhere in o: JSON leaves their meaning open
 * (cJSON reads the first, Python's json the last), so every reader refuses such a document. Writes
 * the first such name found (depth first) to *name (pointing into o) and where it is ("provenance",
 * "genomes[3].nodes[0]"; where must hold "" on entry) into where; returns 1 then, 0 if there is
 * none, -1 if out of memory. O(n log n) over the members. */
NB_HIDDEN int nb__json_duplicate_member(const struct cJSON *o, char *where, size_t where_size, const char **name);

/* Atomic writes in two halves, for writers of several files (lib/export): text into a new temporary
 * file beside path (a unique mkstemp name; the mode of the file it will replace, 0644 for a new one;
 * fsync'ed), its name in *tmp (NULL on failure); then nb__file_commit renames it over path and fsyncs
 * the folder (best effort). commit frees tmp, and removes the file if the rename fails; a writer that
 * gives up before commit removes and frees it itself. */
NB_HIDDEN nb_status nb__file_write_tmp(const char *path, const char *text, size_t len, char **tmp, char *msg,
                                       size_t msg_size);
NB_HIDDEN nb_status nb__file_commit(char *tmp, const char *path, char *msg, size_t msg_size);

/* A genome object (its header checked) and a population checkpoint object, as nb_genome_from_json
 * and nb_pop_from_json read them (lib/io/json.c, for document.c). */
struct nb_genome;
struct nb_pop;
NB_HIDDEN nb_status nb__genome_from_tree(const char *src, const struct cJSON *o, const char *where, struct nb_genome **out,
                                         char *msg, size_t msg_size);
NB_HIDDEN nb_status nb__pop_from_tree(const char *src, const struct cJSON *o, struct nb_pop **out, char *msg,
                                      size_t msg_size);
/* A novelty archive from the object nb_novelty_to_json writes (lib/neat/novelty.c; a checkpoint's
 * "novelty"); messages "src: novelty: ...". */
struct nb_novelty;
NB_HIDDEN nb_status nb__novelty_from_tree(const char *src, const struct cJSON *o, struct nb_novelty **out, char *msg,
                                          size_t msg_size);

/* ------------------------------------------------------------------ configuration tables
 * lib/common/fields.c. A plain-data settings struct (nb_neat_config, nb_trial_config,
 * nb_biped_config) is described once, by a table of its fields; that table alone drives the
 * defaults, the range checks, the JSON reader and the JSON writer, so they can never disagree. */
typedef enum nb__field_type {
    NB__FIELD_DOUBLE,   /* double, written with %.17g */
    NB__FIELD_INT,      /* int, a whole JSON number */
    NB__FIELD_BOOL,     /* int 0 or 1, JSON true / false */
    NB__FIELD_ENUM      /* an enum (int-sized) in [lo, hi], JSON its name (enum_name) */
} nb__field_type;
enum { NB__LO_OPEN = 1, NB__HI_OPEN = 2 };   /* nb__field.open: (lo, ...] and [..., hi) */
typedef struct nb__field {
    const char *name;   /* the JSON member and the struct member */
    size_t offset;
    nb__field_type type;
    double lo, hi;      /* valid range, closed unless open says otherwise */
    int open;
    double def;         /* the default (nb_<config>_default) */
    double def_v1;      /* physics v1's value (nb_biped_config_default_v1); = def elsewhere */
    int later;          /* 1: added after the first recorded files, which lack it ... */
    double ran_with;    /* ... and ran with this value (nb_trial_config_from_recorded_json) */
    const char *(*enum_name)(int v);   /* NB__FIELD_ENUM: the name of value v, NULL for none */
} nb__field;
/* Sets every field of base to its def (or def_v1). */
NB_HIDDEN void nb__fields_default(const nb__field *f, int n, void *base, int v1);
/* The first field of base outside its range: "<what><name> = <value> out of range [lo, hi]" (what:
 * "config field ", "trial config: field "), NB_ERR_INVALID_ARG. */
NB_HIDDEN nb_status nb__fields_validate(const nb__field *f, int n, const void *base, const char *what, char *msg,
                                        size_t msg_size);
/* Reads the members of object o into base (the ones absent keep their values): each must be a field of
 * the table, of its type and in its range, or a name in skip (NULL-terminated, may be NULL), which the
 * caller reads itself. Messages "src: where: field \"name\" ...", NB_ERR_SCHEMA. */
NB_HIDDEN nb_status nb__fields_read(const nb__jctx *c, const struct cJSON *o, const char *where, const nb__field *f,
                                    int n, void *base, const char *const *skip);
/* Adds every field of base to object o, in table order; -1 if one is not finite (or out of memory). */
NB_HIDDEN int nb__fields_write(struct cJSON *o, const nb__field *f, int n, const void *base);
/* The table's field called name, or NULL. */
NB_HIDDEN const nb__field *nb__fields_find(const nb__field *f, int n, const char *name);

#ifdef __cplusplus
}
#endif
#endif
