/* Fuzz target: NEAT config documents (nb_neat_config_from_json). A config that reads must be left
 * unchanged by a refusal, and a valid one must write back and read back to the same fields. */
#include "fuzz.h"
#include "neatbiped/neatbiped.h"

#include <stdio.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = nb_fuzz_text(data, size), msg[512], *j = NULL, *k = NULL;
    nb_neat_config cfg, before, back;
    if (!text) return 0;
    nb_neat_config_default(&cfg);
    before = cfg;
    if (nb_neat_config_from_json(text, &cfg, msg, sizeof msg) == NB_OK) {
        if (nb_neat_config_validate(&cfg, msg, sizeof msg) == NB_OK) {
            NB_FUZZ_ASSERT(nb_neat_config_to_json(&cfg, &j, msg, sizeof msg) == NB_OK);
            nb_neat_config_default(&back);
            NB_FUZZ_ASSERT(nb_neat_config_from_json(j, &back, msg, sizeof msg) == NB_OK);
            NB_FUZZ_ASSERT(nb_neat_config_to_json(&back, &k, msg, sizeof msg) == NB_OK);
            NB_FUZZ_ASSERT(strcmp(j, k) == 0);   /* every field, bit for bit (%.17g) */
        }
    } else
        NB_FUZZ_ASSERT(memcmp(&before, &cfg, sizeof cfg) == 0);   /* unchanged on error */
    nb_free(j);
    nb_free(k);
    free(text);
    return 0;
}
