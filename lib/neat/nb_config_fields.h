/* Private: table of the nb_neat_config fields (name, offset, type, valid range), shared by the
 * validator and the JSON reader/writer so the two can never disagree. */
#ifndef NB_CONFIG_FIELDS_H
#define NB_CONFIG_FIELDS_H

#include "nb_internal.h"
#include <stddef.h>

typedef struct nb_config_field {
    const char *name;
    size_t offset;
    int is_int;
    double lo, hi;
} nb_config_field;

NB_HIDDEN extern const nb_config_field nb__config_fields[];
NB_HIDDEN extern const int nb__config_num_fields;

#endif
