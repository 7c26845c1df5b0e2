/* Fuzz target: champion files as replay, nbexport and embed_loop read them (cli_champion_parse in
 * examples/cli.h: the genome, the recorded morphology and trial settings, from one text). A
 * recorded morphology must be a name the library knows or an error. */
#include "fuzz.h"
#include "../../examples/cli.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = nb_fuzz_text(data, size), msg[512];
    cli_champion c;
    if (!text) return 0;
    if (cli_champion_parse("fuzz.json", text, 1, &c, msg, sizeof msg) == NB_OK) {
        nb_morph m;
        NB_FUZZ_ASSERT(c.genome != NULL);
        if (c.morph[0]) (void)nb_morph_from_name(c.morph, &m, msg, sizeof msg);
        if (c.has_trial) NB_FUZZ_ASSERT(nb_trial_config_validate(&c.trial, msg, sizeof msg) == NB_OK);
        cli_champion_free(&c);
    } else
        NB_FUZZ_ASSERT(c.genome == NULL && strstr(msg, "fuzz.json") != NULL);   /* errors name the file */
    free(text);
    return 0;
}
