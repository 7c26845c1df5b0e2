/* Fuzz target: trial settings (nb_trial_config_from_json, the "trial" section of a config, and
 * nb_trial_config_from_recorded_json, as a champion or checkpoint records them). Settings that read
 * are valid, and write back and read back to the same bits. */
#include "fuzz.h"
#include "neatbiped/neatbiped.h"

#include <stdio.h>

static void round_trip(const nb_trial_config *c)
{
    char msg[512], *j = NULL, *k = NULL, *doc;
    nb_trial_config back;
    size_t n;
    NB_FUZZ_ASSERT(nb_trial_config_validate(c, msg, sizeof msg) == NB_OK);
    NB_FUZZ_ASSERT(nb_trial_config_to_json(c, &j, msg, sizeof msg) == NB_OK);
    n = strlen(j) + 16;
    doc = (char *)malloc(n);
    NB_FUZZ_ASSERT(doc != NULL);
    snprintf(doc, n, "{\"trial\":%s}", j);
    NB_FUZZ_ASSERT(nb_trial_config_from_recorded_json(doc, &back, msg, sizeof msg) == NB_OK);
    NB_FUZZ_ASSERT(nb_trial_config_to_json(&back, &k, msg, sizeof msg) == NB_OK);
    NB_FUZZ_ASSERT(strcmp(j, k) == 0);   /* every field, bit for bit (%.17g) */
    free(doc);
    nb_free(j);
    nb_free(k);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = nb_fuzz_text(data, size), msg[512];
    nb_trial_config cfg, before;
    if (!text) return 0;
    nb_trial_config_default(&cfg);
    before = cfg;
    if (nb_trial_config_from_json(text, &cfg, msg, sizeof msg) == NB_OK) round_trip(&cfg);
    else NB_FUZZ_ASSERT(memcmp(&before, &cfg, sizeof cfg) == 0);
    if (nb_trial_config_from_recorded_json(text, &cfg, msg, sizeof msg) == NB_OK) round_trip(&cfg);
    free(text);
    return 0;
}
