/* Names of the public enums (nb_<enum>_name / nb_<enum>_from_name): one table per enum, the same
 * names that the documents, the programs and the bindings use ("time", "female", "hip_r_coronal",
 * "hidden", "mutual"). _name returns static storage, NULL for a value outside the enum (except
 * nb_dof_name / nb_segment_name: "?", lib/biped/morph.c); _from_name is exact (case-sensitive) and
 * names the accepted values when it refuses one. */
#include "neatbiped/neatbiped.h"
#include "nb_internal.h"

#include <stdio.h>
#include <string.h>

static const char *const status_names[] = {"ok", "invalid_arg", "nomem", "io", "parse", "schema", "version",
                                           "not_found", "state", "unstable", "buffer", "internal"};
static const char *const sex_names[] = {"female", "male"};
static const char *const ctrl_names[NB_CTRL_COUNT] = {"spine_transverse", "hip_r_coronal", "hip_r_sagittal", "knee_r",
                                                      "hip_l_coronal", "hip_l_sagittal", "knee_l"};
static const char *const node_kind_names[] = {"bias", "input", "output", "hidden"};
static const char *const distance_of_names[] = {"hindmost_foot_and_com", "hindmost_foot"};
static const char *const termination_names[] = {"running", "time", "fell", "unstable", "touched"};
static const char *const export_precision_names[] = {"double", "float"};
static const char *const motif_null_names[] = {"mutual", "degree"};

#define COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))

static const char *pick(const char *const *names, int n, int v) { return v >= 0 && v < n ? names[v] : NULL; }

/* The index of name in names, or NB_ERR_NOT_FOUND naming what and the accepted names. */
static nb_status find(const char *what, const char *const *names, int n, const char *name, int *out, char *msg,
                      size_t msg_size)
{
    char list[400];
    size_t off = 0;
    int i;
    if (!name || !out)
        return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_%s_from_name: name or out is NULL", what);
    for (i = 0; i < n; i++)
        if (!strcmp(name, names[i])) {
            *out = i;
            return NB_OK;
        }
    list[0] = '\0';
    for (i = 0; i < n && off < sizeof list; i++)
        off += (size_t)snprintf(list + off, sizeof list - off, "%s%s", i ? ", " : "", names[i]);
    return nb_fail(msg, msg_size, NB_ERR_NOT_FOUND, "unknown %s \"%.60s\" (one of: %s)", what, name, list);
}

#define NB_ENUM_NAMES(E, TABLE, WHAT)                                                                 \
    const char *nb_##E##_name(nb_##E v) { return pick(TABLE, COUNT(TABLE), (int)v); }                 \
    nb_status nb_##E##_from_name(const char *name, nb_##E *out, char *msg, size_t msg_size)          \
    {                                                                                                 \
        int i = 0;                                                                                    \
        nb_status s = find(WHAT, TABLE, COUNT(TABLE), name, &i, msg, msg_size);                       \
        if (s == NB_OK)                                                                               \
            *out = (nb_##E)i;                                                                         \
        return s;                                                                                     \
    }

NB_ENUM_NAMES(status, status_names, "status")
NB_ENUM_NAMES(sex, sex_names, "sex")
NB_ENUM_NAMES(ctrl, ctrl_names, "ctrl")
NB_ENUM_NAMES(node_kind, node_kind_names, "node_kind")
NB_ENUM_NAMES(distance_of, distance_of_names, "distance_of")
NB_ENUM_NAMES(termination, termination_names, "termination")
NB_ENUM_NAMES(export_precision, export_precision_names, "export_precision")
NB_ENUM_NAMES(motif_null, motif_null_names, "motif_null")

/* nb_dof_name and nb_segment_name are lib/biped's (morph.c); their inverses: */
nb_status nb_dof_from_name(const char *name, nb_dof *out, char *msg, size_t msg_size)
{
    const char *names[NB_DOF_COUNT];
    int i;
    nb_status s;
    for (i = 0; i < NB_DOF_COUNT; i++) names[i] = nb_dof_name((nb_dof)i);
    s = find("dof", names, NB_DOF_COUNT, name, &i, msg, msg_size);
    if (s == NB_OK) *out = (nb_dof)i;
    return s;
}

nb_status nb_segment_from_name(const char *name, nb_segment *out, char *msg, size_t msg_size)
{
    const char *names[NB_SEG_COUNT];
    int i;
    nb_status s;
    for (i = 0; i < NB_SEG_COUNT; i++) names[i] = nb_segment_name((nb_segment)i);
    s = find("segment", names, NB_SEG_COUNT, name, &i, msg, msg_size);
    if (s == NB_OK) *out = (nb_segment)i;
    return s;
}
