/* motifs: network motif analysis of evolved controllers (Allen & Faloutsos §V-B).
 *
 *   motifs GENOME... [--size 3|4] [--random N] [--seed S] [--switches K] [--threads T]
 *          [--induced|--noninduced] [--null mutual|degree] [--json] [--draw DIR] [--edges]
 *
 * For each genome (or, with --edges, each edge-list file: the node count, then "from to" pairs)
 * prints the motifs with p < 0.05, p = the fraction of random networks whose frequency is >= the
 * real one. Defaults: both sizes, non-induced counts (MAVisto F1, as in the paper), 1,000 random
 * networks, mfinder-like null (in/out degrees and mutual edges kept, 100 switches per edge),
 * seed 1, all cores. Network i (0-based) uses seed S + i.
 * Pooled (two or more networks): counts are summed over the networks, and random network r of
 * the pool is the sum of random network r of every network; p, z are computed on the sums.
 * --draw DIR writes every significant motif as DIR/<net>_s<size>_c<id>.svg and .dot, labelled
 * with its p-value like the paper's Fig. 7 (<net> = net<i> or pooled). Self-loops are dropped.
 * motifs --classes prints the table of class ids (tests/vectors/motif_classes.tsv). */
#include "neatbiped/io.h"
#include "neatbiped/motif.h"
#include "cli.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#define SIGNIFICANCE 0.05

static void usage(FILE *f)
{
    fprintf(f, "usage: motifs GENOME... [--size 3|4] [--random N] [--seed S] [--switches K] [--threads T]\n"
               "              [--induced|--noninduced] [--null mutual|degree] [--json] [--draw DIR] [--edges]\n"
               "       motifs --classes    (the table of class ids, codes and igraph isoclasses)\n");
    if (f != stdout) return;
    fprintf(f, "Network motifs of evolved controllers (Allen & Faloutsos, section V-B): for each network, the\n"
               "3- and 4-node subgraph classes that occur more often than in random networks with the same\n"
               "degrees (p < %g, p = the fraction of random networks with a count >= the real one).\n"
               "  GENOME...      genome or champion files; with --edges, edge-list files (the node count,\n"
               "                 then \"from to\" pairs of node numbers); two or more are also pooled\n"
               "  --size 3|4     one motif size (default: both)\n"
               "  --random N     random networks per network (default 1000)\n"
               "  --seed S       seed of network 0's random networks; network i uses S + i (default 1)\n"
               "  --switches K   edge switches per edge building each random network (default 100)\n"
               "  --threads T    0 = all cores (the default)\n"
               "  --noninduced   count every subgraph, node set plus edge subset (MAVisto F1, the paper's;\n"
               "                 the default); --induced: only induced subgraphs (mfinder, FANMOD)\n"
               "  --null mutual  random networks keep in/out degrees and mutual edges (mfinder; the default);\n"
               "                 degree: in/out degrees only (igraph rewire)\n"
               "  --json         one JSON document instead of the table\n"
               "  --draw DIR     every significant motif as DIR/<net>_s<size>_c<id>.svg and .dot\n"
               "Exit status: 0 done, 1 an error (a file that cannot be read, a drawing not written), 2 bad usage.\n",
            SIGNIFICANCE);
}

/* The class table (also committed as tests/vectors/motif_classes.tsv). */
static int list_classes(void)
{
    int size, id, i, j;
    printf("# size\tclass\tcode\tigraph_isoclass\tedges\tmutual\tedge list (canonical labelling)\n");
    for (size = 3; size <= 4; size++)
        for (id = 0; id < nb_motif_num_classes(size); id++) {
            nb_motif_class c;
            const char *sep = "";
            nb_motif_class_info(size, id, &c, NULL, 0);
            printf("%d\t%d\t%u\t%d\t%d\t%d\t", size, id, (unsigned)c.code, c.igraph_isoclass, c.num_edges, c.num_mutual);
            for (i = 0; i < size; i++)
                for (j = 0; j < size; j++)
                    if (c.code >> (i * size + j) & 1u) { printf("%s%d>%d", sep, i, j); sep = " "; }
            printf("\n");
        }
    return 0;
}

/* One whole number of an edge list at *p (blanks before it skipped, lines counted); 0 at the end of
 * the text, 1 with the number in *v, -1 if the next word is not a whole number in [lo, hi]. */
static int edge_number(const char **p, long *line, long lo, long hi, long *v)
{
    const char *q = *p, *start;
    int neg = 0;
    long x = 0;
    while (*q == ' ' || *q == '\t' || *q == '\r' || *q == '\n' || *q == '\f' || *q == '\v') {
        if (*q == '\n') (*line)++;
        q++;
    }
    *p = q;
    if (!*q) return 0;
    if (*q == '-' || *q == '+') neg = *q++ == '-';
    start = q;
    for (; *q >= '0' && *q <= '9'; q++) {
        if (x > (hi - lo + 1000) / 10) return -1;   /* far out of range: no overflow */
        x = x * 10 + (*q - '0');
    }
    if (q == start || (*q && !strchr(" \t\r\n\f\v", *q))) return -1;
    x = neg ? -x : x;
    if (x < lo || x > hi) return -1;
    *p = q;
    *v = x;
    return 1;
}

/* An edge-list file's text: the node count (0 .. NB_DIGRAPH_MAX_NODES), then "from to" pairs of
 * node numbers in [0, count - 1], separated by blanks or line breaks. Errors name the file, the
 * line and the value. */
static nb_status edges_from_text(const char *path, const char *text, nb_digraph **out, char *msg, size_t msg_size)
{
    const char *p = text;
    long line = 1, n = 0, a = 0, b = 0;
    int r;
    nb_status st;
    *out = NULL;
    if ((r = edge_number(&p, &line, 0, NB_DIGRAPH_MAX_NODES, &n)) != 1) {
        long big = 0;
        if (r < 0 && edge_number(&p, &line, 0, 2000000000L, &big) == 1)
            cli_msg(msg, msg_size, "%s: line %ld: %ld nodes: a motif graph may have at most %d", path, line, big,
                    NB_DIGRAPH_MAX_NODES);
        else
            cli_msg(msg, msg_size, "%s: line %ld: expected the node count first (a whole number in [0, %d]), not '%.20s'",
                    path, line, NB_DIGRAPH_MAX_NODES, p);
        return NB_ERR_PARSE;
    }
    if ((st = nb_digraph_create((int)n, out, msg, msg_size)) != NB_OK) return st;
    for (;;) {
        long at;
        if ((r = edge_number(&p, &line, 0, n - 1, &a)) == 0) break;
        at = line;
        if (r > 0) r = edge_number(&p, &line, 0, n - 1, &b);
        if (r <= 0) {
            if (r == 0)
                cli_msg(msg, msg_size, "%s: line %ld: an edge from node %ld without its 'to' node", path, at, a);
            else
                cli_msg(msg, msg_size, "%s: line %ld: expected a node number in [0, %ld] (\"from to\" pairs after the node "
                        "count), not '%.20s'", path, line, n - 1, p);
            nb_digraph_destroy(*out);
            *out = NULL;
            return NB_ERR_PARSE;
        }
        if ((st = nb_digraph_add_edge(*out, (int)a, (int)b, msg, msg_size)) != NB_OK) {
            nb_digraph_destroy(*out);
            *out = NULL;
            return st;
        }
    }
    return NB_OK;
}

/* An edge-list file, read once (a pipe works). */
static nb_status load_edges(const char *path, nb_digraph **out, char *msg, size_t msg_size)
{
    char *text = NULL;
    nb_status st = cli_read(path, &text, msg, msg_size);
    *out = NULL;
    if (st != NB_OK) return st;
    st = edges_from_text(path, text, out, msg, msg_size);
    nb_free(text);
    return st;
}

static void caption(double p, int num_random, char *buf, size_t n)
{
    if (p == 0.0) snprintf(buf, n, "p < %g", 1.0 / num_random);
    else snprintf(buf, n, "p = %.3g", p);
}

static int draw(const char *dir, const char *tag, const nb_motif_stat *s, int num_random)
{
    static char buf[16384];
    char path[4096], cap[64];
    int kind;
    caption(s->p, num_random, cap, sizeof cap);
    for (kind = 0; kind < 2; kind++) {
        FILE *f;
        nb_status st = kind ? nb_motif_class_dot(s->size, s->id, cap, buf, sizeof buf, NULL, NULL, 0)
                            : nb_motif_class_svg(s->size, s->id, cap, buf, sizeof buf, NULL, NULL, 0);
        if (st != NB_OK) {
            fprintf(stderr, "motifs: drawing %d-node class %d: %s\n", s->size, s->id, nb_status_str(st));
            return 0;
        }
        snprintf(path, sizeof path, "%s/%s_s%d_c%d.%s", dir, tag, s->size, s->id, kind ? "dot" : "svg");
        f = fopen(path, "w");
        if (!f || fputs(buf, f) == EOF || fclose(f) != 0) {
            fprintf(stderr, "motifs: cannot write %s: %s\n", path, strerror(errno));
            return 0;
        }
    }
    return 1;
}

static void json_num(double v)
{
    if (isfinite(v)) printf("%.10g", v);
    else printf("null");
}

static void json_string(const char *s)
{
    putchar('"');
    for (; *s; s++) {
        if (*s == '"' || *s == '\\') printf("\\%c", *s);
        else if ((unsigned char)*s < 0x20) printf("\\u%04x", (unsigned char)*s);
        else putchar(*s);
    }
    putchar('"');
}

/* Prints one result; returns 0 if a drawing failed. */
static int report(const nb_motif_result *r, const char *title, const char *tag, const nb_digraph *g, int json,
                  const char *draw_dir, int first)
{
    int i, nsig = 0, ok = 1, N = nb_motif_result_num_random(r);
    if (json) {
        char name[3 * 4096 + 4];
        printf("%s\n    {\"name\": ", first ? "" : ",");
        json_string(cli_utf8(title, name, sizeof name));   /* valid JSON for any file name */
        if (g)
            printf(", \"nodes\": %d, \"edges\": %d, \"mutual_pairs\": %d", nb_digraph_num_nodes(g),
                   nb_digraph_num_edges(g), nb_digraph_num_mutual(g));
        printf(", \"motifs\": [");
    } else {
        printf("%s", title);
        if (g)
            printf(" (%d nodes, %d edges, %d mutual pairs)", nb_digraph_num_nodes(g), nb_digraph_num_edges(g),
                   nb_digraph_num_mutual(g));
        printf("\n  size class  code igraph        real        mean          sd        z       p\n");
    }
    for (i = 0; i < nb_motif_result_num_motifs(r); i++) {
        nb_motif_stat s;
        nb_motif_class c;
        int sig;
        nb_motif_result_get(r, i, &s, NULL, 0);
        nb_motif_class_info(s.size, s.id, &c, NULL, 0);
        sig = s.p < SIGNIFICANCE;
        if (json) {
            printf("%s\n      {\"size\": %d, \"class\": %d, \"code\": %u, \"igraph_isoclass\": %d, \"real\": ", i ? "," : "",
                   s.size, s.id, (unsigned)c.code, c.igraph_isoclass);
            json_num(s.real);
            printf(", \"mean\": "); json_num(s.mean);
            printf(", \"sd\": "); json_num(s.sd);
            printf(", \"z\": "); json_num(s.z);
            printf(", \"p\": "); json_num(s.p);
            printf(", \"significant\": %s}", sig ? "true" : "false");
        } else if (sig) {
            printf("  %4d %5d %5u %6d %11.0f %11.2f %11.2f %8.2f %7.4f\n", s.size, s.id, (unsigned)c.code,
                   c.igraph_isoclass, s.real, s.mean, s.sd, s.z, s.p);
        }
        if (sig) {
            nsig++;
            if (draw_dir && !draw(draw_dir, tag, &s, N)) ok = 0;
        }
    }
    if (json) printf("\n    ], \"significant\": %d}", nsig);
    else if (!nsig) printf("  no motif with p < %g\n", SIGNIFICANCE);
    return ok;
}

int main(int argc, char **argv)
{
    nb_motif_config cfg;
    const char **files = NULL;
    nb_motif_result **res = NULL;
    nb_digraph **graphs = NULL;
    const char *draw_dir = NULL;
    int nfiles = 0, json = 0, edges = 0, i, rc = 0;
    long v;
    char msg[512];

    cli_prog = "motifs";
    nb_motif_config_default(&cfg);
    files = (const char **)calloc((size_t)argc, sizeof *files);
    if (!files) return 1;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        int has = i + 1 < argc;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) { usage(stdout); free(files); return 0; }
        else if (!strcmp(a, "--classes")) { rc = list_classes(); free(files); return rc; }
        else if (!strcmp(a, "--json")) json = 1;
        else if (!strcmp(a, "--edges")) edges = 1;
        else if (!strcmp(a, "--induced")) cfg.induced = 1;
        else if (!strcmp(a, "--noninduced")) cfg.induced = 0;
        else if (has && !strcmp(a, "--size")) {
            if (cli_long(a, argv[++i], 3, 4, &v)) { rc = 2; goto done; }
            cfg.size = (int)v;
        } else if (has && !strcmp(a, "--random")) {
            if (cli_long(a, argv[++i], 1, 100000000, &v)) { rc = 2; goto done; }
            cfg.num_random = (int)v;
        } else if (has && !strcmp(a, "--threads")) {
            if (cli_long(a, argv[++i], 0, 256, &v)) { rc = 2; goto done; }
            cfg.num_threads = (int)v;
        } else if (has && !strcmp(a, "--seed")) {
            if (cli_u64(a, argv[++i], &cfg.seed)) { rc = 2; goto done; }
        } else if (has && !strcmp(a, "--switches")) {
            if (cli_double(a, argv[++i], 0.0, 1e6, &cfg.switches_per_edge)) { rc = 2; goto done; }
        } else if (has && !strcmp(a, "--null")) {
            i++;
            if (!strcmp(argv[i], "mutual")) cfg.null_model = NB_MOTIF_NULL_MUTUAL;
            else if (!strcmp(argv[i], "degree")) cfg.null_model = NB_MOTIF_NULL_DEGREE;
            else { fprintf(stderr, "motifs: --null %s: expected mutual or degree\n", argv[i]); rc = 2; goto done; }
        } else if (has && !strcmp(a, "--draw")) draw_dir = argv[++i];
        else if (a[0] == '-' && a[1]) {
            static const char *const valued[] = {"--size", "--random", "--threads", "--seed", "--switches", "--null", "--draw"};
            size_t k;
            int needs = 0;
            for (k = 0; k < sizeof valued / sizeof valued[0]; k++) needs |= !strcmp(a, valued[k]);
            if (needs) fprintf(stderr, "motifs: %s needs a value\n", a);
            else fprintf(stderr, "motifs: unknown option '%s'\n", a);
            usage(stderr);
            rc = 2; goto done;
        } else files[nfiles++] = a;
    }
    if (!nfiles) { usage(stderr); rc = 2; goto done; }
    if (nb_motif_config_validate(&cfg, msg, sizeof msg) != NB_OK) { fprintf(stderr, "motifs: %s\n", msg); rc = 2; goto done; }
    if (draw_dir && mkdir(draw_dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "motifs: cannot create %s: %s\n", draw_dir, strerror(errno));
        rc = 1; goto done;
    }
    if (draw_dir) {   /* said once, before any work (not once per motif) */
        struct stat st;
        if (stat(draw_dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
            fprintf(stderr, "motifs: --draw %s is not a folder\n", draw_dir);
            rc = 1; goto done;
        }
    }
    res = (nb_motif_result **)calloc((size_t)nfiles, sizeof *res);
    graphs = (nb_digraph **)calloc((size_t)nfiles, sizeof *graphs);
    if (!res || !graphs) { rc = 1; goto done; }
    for (i = 0; i < nfiles; i++) {
        nb_status st;
        nb_motif_config c = cfg;
        if (edges) st = load_edges(files[i], &graphs[i], msg, sizeof msg);
        else {
            nb_genome *gen = NULL;
            st = nb_genome_load(files[i], &gen, msg, sizeof msg);
            if (st == NB_OK) st = nb_digraph_from_genome(gen, &graphs[i], msg, sizeof msg);
            nb_genome_destroy(gen);
        }
        if (st == NB_OK) {
            c.seed = cfg.seed + (uint64_t)i;
            st = nb_motif_analyze(graphs[i], &c, &res[i], msg, sizeof msg);
        }
        if (st != NB_OK) {
            if (strstr(msg, files[i])) fprintf(stderr, "motifs: %s\n", msg);   /* the message names the file */
            else fprintf(stderr, "motifs: %s: %s\n", files[i], msg);
            rc = 1; goto done;
        }
    }
    if (json) {
        printf("{\n  \"convention\": \"%s\", \"size\": %s, \"random\": %d, \"seed\": %llu, \"switches_per_edge\": %g,"
               " \"null\": \"%s\", \"significance\": %g,\n  \"networks\": [",
               cfg.induced ? "induced" : "noninduced (MAVisto F1)", cfg.size == 0 ? "[3, 4]" : cfg.size == 3 ? "[3]" : "[4]",
               cfg.num_random, (unsigned long long)cfg.seed, cfg.switches_per_edge,
               cfg.null_model == NB_MOTIF_NULL_MUTUAL ? "mutual" : "degree", SIGNIFICANCE);
    } else {
        printf("motifs: %s counts, %d random networks (null: %s; %g switches per edge, seed %llu+i), significant = p < %g\n"
               "class ids and codes: include/neatbiped/motif.h (code = mfinder id; igraph = Graph.isoclass)\n\n",
               cfg.induced ? "induced" : "non-induced (MAVisto F1)", cfg.num_random,
               cfg.null_model == NB_MOTIF_NULL_MUTUAL ? "mfinder-like: in/out degrees and mutual edges kept"
                                                     : "in/out degrees kept (igraph rewire)",
               cfg.switches_per_edge, (unsigned long long)cfg.seed, SIGNIFICANCE);
    }
    for (i = 0; i < nfiles; i++) {
        char tag[32];
        snprintf(tag, sizeof tag, "net%d", i);
        if (!report(res[i], files[i], tag, graphs[i], json, draw_dir, i == 0)) rc = 1;
        if (!json) printf("\n");
    }
    if (json) printf("\n  ]");
    if (nfiles > 1) {
        nb_motif_result *pool = NULL;
        if (nb_motif_pool((const nb_motif_result *const *)res, nfiles, &pool, msg, sizeof msg) != NB_OK) {
            fprintf(stderr, "motifs: pooling: %s\n", msg);
            rc = 1;
        } else {
            char title[64];
            snprintf(title, sizeof title, "pooled over %d networks (summed counts)", nfiles);
            if (json) printf(",\n  \"pooled\": ");
            if (!report(pool, title, "pooled", NULL, json, draw_dir, 1)) rc = 1;
            if (!json) printf("\n");
        }
        nb_motif_result_destroy(pool);
    }
    if (json) printf("\n}\n");
done:
    if (res)
        for (i = 0; i < nfiles; i++) nb_motif_result_destroy(res[i]);
    if (graphs)
        for (i = 0; i < nfiles; i++) nb_digraph_destroy(graphs[i]);
    free(res);
    free(graphs);
    free(files);
    return rc;
}
