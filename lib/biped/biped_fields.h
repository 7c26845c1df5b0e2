/* Private: the table of the nb_biped_config fields (lib/biped/biped_config.c), which the trial
 * settings' reader and writer (lib/trial/trial.c) use for their "biped" member. */
#ifndef NB_BIPED_FIELDS_H
#define NB_BIPED_FIELDS_H

#include "nb_internal.h"
#include "neatbiped/biped.h"

NB_HIDDEN extern const nb__field nb__biped_fields[];
NB_HIDDEN extern const int nb__biped_num_fields;
/* The checks that involve two fields (after each field's own range); prefix as in the field messages. */
/* The body spec a config makes of a morphology's: the hips' sagittal range [-r, r] (hip_sagittal_range;
 * Table I's pi/16 by default, the same bits as the tables'). nb_biped_create and the MJCF export. */
NB_HIDDEN void nb__biped_spec_apply_config(nb_body_spec *sp, const nb_biped_config *cfg);
NB_HIDDEN nb_status nb__biped_config_check_pairs(const nb_biped_config *cfg, const char *prefix, char *msg, size_t msg_size);

#endif
