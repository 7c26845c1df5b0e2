/* What a genome identity (nb_genome_hash) saves a walking run: resumes an evolve checkpoint for a
 * few generations and evaluates each genome only if no genome with the same hash was evaluated in
 * this or the previous generation under the same harness (the trial is deterministic, so the
 * fitness would be the same bits). Every reused fitness of the first generations is also checked
 * by running the trial anyway.
 *
 *   build/bench/elite_copies CHECKPOINT GENS [CHECK]
 *     CHECKPOINT  an evolve checkpoint (data/runs/<run>/checkpoint.json); it is only read
 *     GENS        generations to run from it
 *     CHECK       reused fitnesses re-run per generation to confirm them (default 8)
 * Prints one line per generation:
 *   gen G harness H: N genomes, C copies of the previous generation, D duplicates within it,
 *   saved S of N trials (P %), checked K reused fitnesses: all equal
 * and a last line "elite_copies RUN: saved S of T trials (P %) over generations 2..GENS", the first
 * generation having no previous one to reuse. Single-threaded; a generation of 512 trials takes
 * about 25-40 s. The population runs as evolve would run it, so the figures are those of the run. */
#include <neatbiped/neatbiped.h>

#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct seen {
    uint64_t hash;
    double fitness;
} seen;

static int find(const seen *v, int n, uint64_t h)
{
    int i;
    for (i = 0; i < n; i++)
        if (v[i].hash == h)
            return i;
    return -1;
}

int main(int argc, char **argv)
{
    static const char key[] = "\n\"population\": ";
    char msg[512], *text = NULL, *pj, *end;
    cJSON *doc;
    const cJSON *ev;
    nb_pop *pop = NULL;
    nb_trial_config tc;
    nb_morph morph;
    seen *prev, *cur;
    int gens, check = 8, g, nprev = 0, n;
    long total = 0, saved_all = 0;
    double prev_hs = -1.0;
    if (argc < 3) {
        fprintf(stderr, "usage: elite_copies CHECKPOINT GENS [CHECK]\n");
        return 2;
    }
    gens = atoi(argv[2]);
    if (argc > 3)
        check = atoi(argv[3]);
    if (nb_file_read(argv[1], &text, NULL, msg, sizeof msg) != NB_OK) {
        fprintf(stderr, "elite_copies: %s\n", msg);
        return 1;
    }
    doc = cJSON_Parse(text);
    ev = doc ? cJSON_GetObjectItemCaseSensitive(doc, "evolve") : NULL;
    pj = strstr(text, key);
    end = strrchr(text, '}');
    if (!ev || !pj || !end || !cJSON_IsString(cJSON_GetObjectItemCaseSensitive(ev, "morph"))) {
        fprintf(stderr, "elite_copies: %s is not an evolve checkpoint\n", argv[1]);
        return 1;
    }
    if (nb_morph_from_name(cJSON_GetObjectItemCaseSensitive(ev, "morph")->valuestring, &morph, msg, sizeof msg) != NB_OK ||
        nb_trial_config_from_recorded_json(text, &tc, msg, sizeof msg) != NB_OK) {
        fprintf(stderr, "elite_copies: %s\n", msg);
        return 1;
    }
    pj += sizeof key - 1;
    *end = 0;
    if (nb_pop_from_json(pj, &pop, msg, sizeof msg) != NB_OK) {
        fprintf(stderr, "elite_copies: %s\n", msg);
        return 1;
    }
    cJSON_Delete(doc);
    nb_free(text);
    n = nb_pop_size(pop);
    prev = calloc((size_t)n, sizeof *prev);
    cur = calloc((size_t)n, sizeof *cur);
    for (g = 0; g < gens; g++) {
        int gen = nb_pop_generation(pop), i, ncur = 0, copies = 0, dups = 0, checked = 0, bad = 0;
        double hs = nb_harness_strength(gen, tc.harness_gens);
        if (hs != prev_hs)
            nprev = 0; /* another fitness function: nothing carries over */
        for (i = 0; i < n; i++) {
            const nb_genome *x = nb_pop_genome(pop, i);
            uint64_t h = nb_genome_hash(x);
            int j = find(cur, ncur, h), k = j < 0 ? find(prev, nprev, h) : -1;
            double f;
            if (j >= 0 || k >= 0) {
                f = j >= 0 ? cur[j].fitness : prev[k].fitness;
                dups += j >= 0;
                copies += j < 0;
                if (checked < check) {
                    nb_trial_result r;
                    if (nb_trial_run(x, &morph, &tc, hs, &r, msg, sizeof msg) != NB_OK) {
                        fprintf(stderr, "elite_copies: %s\n", msg);
                        return 1;
                    }
                    bad += r.fitness != f;
                    checked++;
                }
            } else {
                nb_trial_result r;
                if (nb_trial_run(x, &morph, &tc, hs, &r, msg, sizeof msg) != NB_OK) {
                    fprintf(stderr, "elite_copies: %s\n", msg);
                    return 1;
                }
                f = r.fitness;
            }
            if (j < 0) {
                cur[ncur].hash = h;
                cur[ncur++].fitness = f;
            }
            nb_pop_set_fitness(pop, i, f, NULL, 0);
        }
        printf("gen %d harness %g: %d genomes, %d copies of the previous generation, %d duplicates within it, saved %d of %d "
               "trials (%.1f %%), checked %d reused fitnesses: %s\n",
               gen, hs, n, copies, dups, copies + dups, n, 100.0 * (copies + dups) / n, checked, bad ? "SOME DIFFER" : "all equal");
        fflush(stdout);
        if (g > 0) {
            total += n;
            saved_all += copies + dups;
        }
        if (bad)
            return 1;
        if (nb_pop_advance(pop, msg, sizeof msg) != NB_OK) {
            fprintf(stderr, "elite_copies: %s\n", msg);
            return 1;
        }
        memcpy(prev, cur, (size_t)ncur * sizeof *cur);
        nprev = ncur;
        prev_hs = hs;
    }
    if (total > 0)
        printf("elite_copies %s: saved %ld of %ld trials (%.1f %%) over generations 2..%d\n", argv[1], saved_all, total,
               100.0 * saved_all / total, gens);
    nb_pop_destroy(pop);
    free(prev);
    free(cur);
    return 0;
}
