/* Fuzz target: checkpoints. The input is read both as a population checkpoint (nb_pop_from_json) and
 * as the run checkpoint evolve writes and resumes (nb_checkpoint_from_json: evolve's own fields, the
 * trial settings and the population); a population that loads must write back to text that reads
 * back to the same text, and must survive a generation (what evolve --resume does next); a run
 * checkpoint that loads must write back to the same text. */
#include <stdio.h>
#include "fuzz.h"
#include "neatbiped/neatbiped.h"
#define MSG 512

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
        for (i = 0; i < nb_pop_size(p); i++) NB_FUZZ_ASSERT(nb_pop_set_fitness(p, i, 1.0 + (i % 3), NULL, 0) == NB_OK);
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
    nb_checkpoint *ck = NULL;
    if (!text) return 0;
    if (nb_pop_from_json(text, &p, msg, sizeof msg) == NB_OK) {
        one_generation(p);
        nb_pop_destroy(p);
        p = NULL;
    }
    if (nb_checkpoint_from_json(text, &ck, msg, sizeof msg) == NB_OK) {
        const nb_run_state *rs = nb_checkpoint_run_state(ck);
        char *a = NULL, *b = NULL;
        nb_checkpoint *ck2 = NULL;
        NB_FUZZ_ASSERT(rs->gens >= 1 && rs->checkpoint_every >= 1 && rs->evaluations >= 0);
        NB_FUZZ_ASSERT(nb_trial_config_validate(nb_checkpoint_trial(ck), msg, sizeof msg) == NB_OK);
        NB_FUZZ_ASSERT(nb_checkpoint_to_json(ck, &a, msg, sizeof msg) == NB_OK);
        NB_FUZZ_ASSERT(nb_checkpoint_from_json(a, &ck2, msg, sizeof msg) == NB_OK);
        NB_FUZZ_ASSERT(nb_checkpoint_to_json(ck2, &b, msg, sizeof msg) == NB_OK);
        NB_FUZZ_ASSERT(strcmp(a, b) == 0);
        nb_free(a);
        nb_free(b);
        nb_checkpoint_destroy(ck2);
        one_generation(nb_checkpoint_pop(ck));
        nb_checkpoint_destroy(ck);
    } else
        NB_FUZZ_ASSERT(ck == NULL);
    free(text);
    return 0;
}
