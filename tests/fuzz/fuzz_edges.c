/* Fuzz target: edge-list files as motifs --edges reads them (its edges_from_text: the node count,
 * then "from to" pairs). A graph that reads must have its census taken. */
#include "fuzz.h"
#define main motifs_main
#include "../../examples/motifs.c"
#undef main

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = nb_fuzz_text(data, size), msg[512];
    nb_digraph *g = NULL;
    if (!text) return 0;
    if (edges_from_text("fuzz.edges", text, &g, msg, sizeof msg) == NB_OK) {
        uint64_t counts[NB_MOTIF_NUM_CLASSES3 + NB_MOTIF_NUM_CLASSES4];
        NB_FUZZ_ASSERT(g != NULL);
        if (nb_digraph_num_nodes(g) <= 64)   /* the census of a large graph costs too much per input */
            NB_FUZZ_ASSERT(nb_motif_census(g, 0, 0, counts, sizeof counts / sizeof counts[0], msg, sizeof msg) == NB_OK);
        nb_digraph_destroy(g);
    } else
        NB_FUZZ_ASSERT(g == NULL && strstr(msg, "fuzz.edges") != NULL);
    free(text);
    return 0;
}
