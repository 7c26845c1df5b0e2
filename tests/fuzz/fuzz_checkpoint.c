/* Fuzz target: checkpoints. The input is read both as a population checkpoint (nb_pop_from_json) and
 * as evolve's checkpoint file (its checkpoint_from_text: evolve's own fields, the trial settings and
 * the population); a population that loads must write back to text that reads back to the same
 * text, and must survive a generation (what evolve --resume does next). */
#include "fuzz.h"
#define main evolve_main
#include "../../examples/evolve.c"
#undef main

static void one_generation(nb_pop *p)
{
    char msg[512], *a = NULL, *b = NULL;
    nb_pop *q = NULL;
    int i;
    NB_FUZZ_ASSERT(nb_pop_to_json(p, &a, msg, sizeof msg) == NB_OK);
    NB_FUZZ_ASSERT(nb_pop_from_json(a, &q, msg, sizeof msg) == NB_OK);
    NB_FUZZ_ASSERT(nb_pop_to_json(q, &b, msg, sizeof msg) == NB_OK);
    NB_FUZZ_ASSERT(strcmp(a, b) == 0);
    if (nb_pop_size(p) <= 64) {   /* a generation of a large population costs too much per input */
        for (i = 0; i < nb_pop_size(p); i++) NB_FUZZ_ASSERT(nb_pop_set_fitness(p, i, 1.0 + (i % 3)) == NB_OK);
        (void)nb_pop_advance(p, msg, sizeof msg);
    }
    nb_pop_destroy(q);
    nb_free(a);
    nb_free(b);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = nb_fuzz_text(data, size), msg[MSG];
    nb_pop *p = NULL;
    run_state rs;
    nb_trial_config tc;
    if (!text) return 0;
    if (nb_pop_from_json(text, &p, msg, sizeof msg) == NB_OK) {
        one_generation(p);
        nb_pop_destroy(p);
        p = NULL;
    }
    memset(&rs, 0, sizeof rs);
    rs.champ_gen = -1;
    nb_trial_config_default(&tc);
    if (checkpoint_from_text("fuzz.json", text, &p, &rs, &tc, msg, sizeof msg) == NB_OK) {
        NB_FUZZ_ASSERT(p != NULL && rs.gens >= 1 && rs.ckpt_every >= 1 && rs.evaluations >= 0);
        one_generation(p);
        nb_pop_destroy(p);
    } else
        NB_FUZZ_ASSERT(p == NULL);
    free(text);
    return 0;
}
