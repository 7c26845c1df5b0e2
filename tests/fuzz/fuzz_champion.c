/* Fuzz target: champion files as replay, nbexport and embed_loop read them (nb_champion_from_json:
 * the genome, the recorded morphology and trial settings, from one text). A recorded morphology must
 * be a name the library knows or an error; a champion that loads writes back to text that loads
 * back to the same text. */
#include <stdio.h>
#include "fuzz.h"
#include "neatbiped/neatbiped.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = nb_fuzz_text(data, size), msg[512];
    nb_champion *c = NULL;
    if (!text) return 0;
    if (nb_champion_from_json(text, &c, msg, sizeof msg) == NB_OK) {
        nb_morph m;
        char *a = NULL, *b = NULL;
        nb_champion *c2 = NULL;
        NB_FUZZ_ASSERT(nb_champion_genome(c) != NULL);
        if (nb_champion_morph(c)) (void)nb_morph_from_name(nb_champion_morph(c), &m, msg, sizeof msg);
        if (nb_champion_trial(c)) NB_FUZZ_ASSERT(nb_trial_config_validate(nb_champion_trial(c), msg, sizeof msg) == NB_OK);
        NB_FUZZ_ASSERT(nb_champion_to_json(c, &a, msg, sizeof msg) == NB_OK);
        NB_FUZZ_ASSERT(nb_champion_from_json(a, &c2, msg, sizeof msg) == NB_OK);
        NB_FUZZ_ASSERT(nb_champion_to_json(c2, &b, msg, sizeof msg) == NB_OK);
        NB_FUZZ_ASSERT(strcmp(a, b) == 0);
        nb_free(a);
        nb_free(b);
        nb_champion_destroy(c2);
        nb_champion_destroy(c);
    } else
        NB_FUZZ_ASSERT(c == NULL && strstr(msg, "champion JSON") != NULL);   /* errors name the text */
    free(text);
    return 0;
}
