/* Private: the table of the nb_biped_config fields (lib/biped/biped_config.c), which the trial
 * settings' reader and writer (lib/trial/trial.c) use for their "biped" member. */
#ifndef NB_BIPED_FIELDS_H
#define NB_BIPED_FIELDS_H

#include "nb_internal.h"
#include "neatbiped/biped.h"

NB_HIDDEN extern const nb__field nb__biped_fields[];
NB_HIDDEN extern const int nb__biped_num_fields;
/* The checks that involve two fields (after each field's own range); prefix as in the field messages. */
NB_HIDDEN nb_status nb__biped_config_check_pairs(const nb_biped_config *cfg, const char *prefix, char *msg, size_t msg_size);

#endif
