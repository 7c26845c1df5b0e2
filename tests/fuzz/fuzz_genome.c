/* Fuzz target: genome documents (nb_genome_from_json; a champion file's "genome" member too). A
 * genome that loads must write back and read back to the same text, compile into a network that
 * steps, and give its motif graph. */
#include "fuzz.h"
#include "neatbiped/neatbiped.h"

#include <stdio.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = nb_fuzz_text(data, size), msg[512], *a = NULL, *b = NULL;
    nb_genome *g = NULL, *h = NULL;
    if (!text) return 0;
    if (nb_genome_from_json(text, &g, msg, sizeof msg) == NB_OK) {
        nb_net *net = NULL;
        nb_digraph *dg = NULL;
        NB_FUZZ_ASSERT(nb_genome_to_json(g, &a, msg, sizeof msg) == NB_OK);
        NB_FUZZ_ASSERT(nb_genome_from_json(a, &h, msg, sizeof msg) == NB_OK);
        NB_FUZZ_ASSERT(nb_genome_to_json(h, &b, msg, sizeof msg) == NB_OK);
        NB_FUZZ_ASSERT(strcmp(a, b) == 0);
        if (nb_net_compile(g, &net, msg, sizeof msg) == NB_OK) {
            nb_net_state *st = NULL;
            if (nb_net_state_create(net, &st, NULL, 0) == NB_OK) {
                double in[64] = {0};
                int k;
                if (nb_net_num_inputs(net) <= 64)
                    for (k = 0; k < 3; k++) nb_net_step(st, in);
                nb_net_state_destroy(st);
            }
            nb_net_destroy(net);
        }
        if (nb_digraph_from_genome(g, &dg, msg, sizeof msg) == NB_OK) {
            NB_FUZZ_ASSERT(nb_digraph_num_nodes(dg) == nb_genome_num_nodes(g));
            nb_digraph_destroy(dg);
        }
    } else
        NB_FUZZ_ASSERT(g == NULL && msg[0]);
    nb_free(a);
    nb_free(b);
    nb_genome_destroy(g);
    nb_genome_destroy(h);
    free(text);
    return 0;
}
