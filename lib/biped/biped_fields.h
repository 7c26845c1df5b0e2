/* Private: the table of the nb_biped_config fields (lib/biped/biped_config.c), which the trial
 * settings' reader and writer (lib/trial/trial.c) use for their "biped" member. */
#ifndef NB_BIPED_FIELDS_H
#define NB_BIPED_FIELDS_H

#include "nb_internal.h"

NB_HIDDEN extern const nb__field nb__biped_fields[];
NB_HIDDEN extern const int nb__biped_num_fields;

#endif
