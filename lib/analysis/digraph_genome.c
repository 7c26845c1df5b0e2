/* nb_digraph_from_genome, in its own file so that the rest of the motif code links without lib/neat. */
#include "motif_internal.h"

nb_status nb_digraph_from_genome(const nb_genome *genome, nb_digraph **out, char *msg, size_t msg_size)
{
    nb_digraph *g;
    nb_status st;
    int i, nc;
    if (!out) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_digraph_from_genome: out is NULL");
    *out = NULL;
    if (!genome) return nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_digraph_from_genome: genome is NULL");
    st = nb_digraph_create(nb_genome_num_nodes(genome), &g, msg, msg_size);
    if (st != NB_OK) return st;
    nc = nb_genome_num_conns(genome);
    for (i = 0; i < nc; i++) {
        nb_conn_info c;
        st = nb_genome_conn(genome, i, &c, NULL, 0);
        if (st != NB_OK) {
            nb_digraph_destroy(g);
            return nb_fail(msg, msg_size, st, "nb_digraph_from_genome: connection %d of %d unreadable", i, nc);
        }
        st = nb_digraph_add_edge(g, c.from, c.to, msg, msg_size);
        if (st != NB_OK) {
            nb_digraph_destroy(g);
            return st;
        }
    }
    *out = g;
    return NB_OK;
}
