/* Fuzz target: morphology names (nb_morph_from_name: "female-p50", "male-h5-w95-b50", ...). A name
 * that reads gives a body the physics can build a spec for, and its canonical name reads back to
 * the same body. */
#include "fuzz.h"
#include "neatbiped/neatbiped.h"

#include <stdio.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = nb_fuzz_text(data, size > 256 ? 256 : size), msg[512];
    nb_morph m, back;
    if (!text) return 0;
    if (nb_morph_from_name(text, &m, msg, sizeof msg) == NB_OK) {
        nb_body_spec spec;
        NB_FUZZ_ASSERT(nb_body_spec_from_morph(&m, &spec, msg, sizeof msg) == NB_OK);
        NB_FUZZ_ASSERT(nb_morph_from_name(m.name, &back, msg, sizeof msg) == NB_OK);
        NB_FUZZ_ASSERT(strcmp(back.name, m.name) == 0 && back.sex == m.sex && back.height_m == m.height_m &&
                       back.mass_kg == m.mass_kg && back.breadth_m == m.breadth_m);
    }
    free(text);
    return 0;
}
