/* Private: table of the nb_neat_config fields (name, offset, type, valid range; nb__field of
 * nb_internal.h), shared by the validator and the JSON reader/writer so the three can never disagree.
 * The defaults stay in nb_neat_config_default, each with the paper's reason. */
#ifndef NB_CONFIG_FIELDS_H
#define NB_CONFIG_FIELDS_H

#include "nb_internal.h"

NB_HIDDEN extern const nb__field nb__config_fields[];
NB_HIDDEN extern const int nb__config_num_fields;

#endif
