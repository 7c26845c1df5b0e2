/* Private helpers shared by all parts of the library. Not installed. */
#ifndef NB_INTERNAL_H
#define NB_INTERNAL_H

#include "neatbiped/common.h"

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

/* cJSON_PrintUnformatted(item) copied into memory of our own malloc (nb_free releases it), so
 * text handed to a caller never depends on the process's cJSON hooks; NULL if out of memory. */
struct cJSON;
NB_HIDDEN char *nb__json_print(const struct cJSON *item);

/* The shared JSON toolkit of lib/io/json.c, for the other document readers and writers of lib/io
 * (document.c). src names the text in messages (a file name, "champion JSON"); where the place in
 * it ("" for the document, "provenance", "evolve"); every message reads "src: where: ...". */
struct nb_genome;
struct nb_pop;
/* Parses text as one JSON value (messages with line and column; duplicate members refused). */
NB_HIDDEN nb_status nb__json_parse(const char *src, const char *text, struct cJSON **out, char *msg, size_t msg_size);
/* A formatted error in that form. */
NB_HIDDEN nb_status nb__json_fail(const char *src, const char *where, nb_status s, char *msg, size_t msg_size,
                                  const char *fmt, ...) NB_PRINTF(6, 7);
/* Member name of o as a finite number in [lo, hi] (a whole number if whole); a missing member is an
 * error too (test for it first when it is optional). */
NB_HIDDEN nb_status nb__json_get_number(const char *src, const struct cJSON *o, const char *where, const char *name,
                                        double lo, double hi, int whole, double *out, char *msg, size_t msg_size);
/* Member name of o as a string of decimal digits holding a 64-bit number. */
NB_HIDDEN nb_status nb__json_get_u64(const char *src, const struct cJSON *o, const char *where, const char *name,
                                     uint64_t *out, char *msg, size_t msg_size);
/* A genome object (its header checked) and a population checkpoint object, as nb_genome_from_json
 * and nb_pop_from_json read them. */
NB_HIDDEN nb_status nb__genome_from_tree(const char *src, const struct cJSON *o, const char *where, struct nb_genome **out,
                                         char *msg, size_t msg_size);
NB_HIDDEN nb_status nb__pop_from_tree(const char *src, const struct cJSON *o, struct nb_pop **out, char *msg,
                                      size_t msg_size);
/* Adds x to object o as member name; on failure (x NULL, or out of memory) x is freed and -1
 * returned, else 0 (lib/io/json.c; every JSON writer of the library uses it). */
NB_HIDDEN int nb__json_add_item(struct cJSON *o, const char *name, struct cJSON *x);
/* A double as a raw JSON number that reads back to the same bits (%.17g, '.' whatever the locale);
 * NULL if v is not finite or out of memory. */
NB_HIDDEN struct cJSON *nb__json_double(double v);

/* Two members of one object with the same name, anywhere in o: JSON leaves their meaning open
 * (cJSON reads the first, Python's json the last), so every reader refuses such a document. Writes
 * the first such name found (depth first) to *name (pointing into o) and where it is ("provenance",
 * "genomes[3].nodes[0]"; where must hold "" on entry) into where; returns 1 then, 0 if there is
 * none, -1 if out of memory. O(n log n) over the members (lib/io/json.c). */
NB_HIDDEN int nb__json_duplicate_member(const struct cJSON *o, char *where, size_t where_size, const char **name);

/* Atomic writes in two halves (lib/io/json.c), for writers of several files (lib/export): text into
 * a new temporary file beside path (a unique mkstemp name; the mode of the file it will replace,
 * 0644 for a new one; fsync'ed), its name in *tmp (NULL on failure); then nb__file_commit renames
 * it over path and fsyncs the folder (best effort). commit frees tmp, and removes the file if the
 * rename fails; a writer that gives up before commit removes and frees it itself. */
NB_HIDDEN nb_status nb__file_write_tmp(const char *path, const char *text, size_t len, char **tmp, char *msg,
                                       size_t msg_size);
NB_HIDDEN nb_status nb__file_commit(char *tmp, const char *path, char *msg, size_t msg_size);

#ifdef __cplusplus
}
#endif
#endif
