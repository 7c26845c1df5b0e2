/* A host program outside the tree (tests/test_install.c copies it into a folder of its own and
 * builds it with pkg-config against an installed libneatbiped): public calls only.
 *   host_app CHAMPION CHECKPOINT EXPECTED
 * replays CHAMPION on its recorded body with its recorded trial settings and checks the recorded
 * distance; resumes the run of CHECKPOINT for one generation as evolve does (trials at the harness
 * strength of the generation, stagnation reset while the harness fades, advance) and checks that the
 * population is the one in the checkpoint EXPECTED that evolve wrote after that generation. */
#include <neatbiped/neatbiped.h>
#include <stdio.h>
#include <string.h>

static int fail(const char *what, const char *msg)
{
    fprintf(stderr, "host_app: %s: %s\n", what, msg);
    return 1;
}

int main(int argc, char **argv)
{
    char msg[512], *mine = NULL, *theirs = NULL;
    nb_champion *c = NULL;
    nb_checkpoint *ck = NULL, *want = NULL;
    const nb_champion_result *rec;
    const nb_trial_config *tc;
    nb_trial_config gtc;
    nb_trial_result r;
    nb_morph m;
    nb_pop *pop;
    int i, gen, rc = 1;
    double hs;
    if (argc != 4) return fail("usage", "host_app CHAMPION CHECKPOINT EXPECTED");
    /* the champion, replayed */
    if (nb_champion_load(argv[1], &c, msg, sizeof msg) != NB_OK) return fail(argv[1], msg);
    if (nb_champion_run(c, 0.0, &r, msg, sizeof msg) != NB_OK) { rc = fail(argv[1], msg); goto out; }
    rec = nb_champion_result_get(c);
    if (!rec || r.distance_m != rec->distance_m) { rc = fail(argv[1], "the replay differs from the recorded result"); goto out; }
    printf("champion %s: replayed to its recorded distance, %.3f m in %.2f s (%s)\n", nb_champion_morph(c), r.distance_m,
           r.duration_s, nb_termination_name(r.termination));
    /* the run, resumed for one generation */
    if (nb_checkpoint_load(argv[2], &ck, msg, sizeof msg) != NB_OK) { rc = fail(argv[2], msg); goto out; }
    pop = nb_checkpoint_pop(ck);
    tc = nb_checkpoint_trial(ck);
    if (nb_morph_from_name(nb_checkpoint_morph(ck), &m, msg, sizeof msg) != NB_OK) { rc = fail(argv[2], msg); goto out; }
    gen = nb_pop_generation(pop);
    hs = nb_harness_strength(gen, tc->harness_gens);
    if (nb_trial_config_for_generation(tc, gen, &gtc, msg, sizeof msg) != NB_OK) { rc = fail(argv[2], msg); goto out; }   /* as evolve does */
    for (i = 0; i < nb_pop_size(pop); i++)
        if (nb_trial_run(nb_pop_genome(pop, i), &m, &gtc, hs, &r, msg, sizeof msg) != NB_OK ||
            nb_pop_set_fitness(pop, i, r.fitness, msg, sizeof msg) != NB_OK) { rc = fail(argv[2], msg); goto out; }
    if (gen > 0 && hs != nb_harness_strength(gen - 1, tc->harness_gens) && nb_pop_reset_stagnation(pop, msg, sizeof msg) != NB_OK) {
        rc = fail(argv[2], msg);
        goto out;
    }
    if (nb_pop_advance(pop, msg, sizeof msg) != NB_OK) { rc = fail(argv[2], msg); goto out; }
    if (nb_checkpoint_load(argv[3], &want, msg, sizeof msg) != NB_OK) { rc = fail(argv[3], msg); goto out; }
    if (nb_pop_to_json(pop, &mine, msg, sizeof msg) != NB_OK || nb_pop_to_json(nb_checkpoint_pop(want), &theirs, msg, sizeof msg) != NB_OK) {
        rc = fail("nb_pop_to_json", msg);
        goto out;
    }
    if (strcmp(mine, theirs) != 0) { rc = fail(argv[3], "the resumed population differs from evolve's"); goto out; }
    printf("resumed generation %d -> %d: the population evolve wrote, bit for bit\n", gen, nb_pop_generation(pop));
    rc = 0;
out:
    nb_free(mine);
    nb_free(theirs);
    nb_checkpoint_destroy(want);
    nb_checkpoint_destroy(ck);
    nb_champion_destroy(c);
    return rc;
}
