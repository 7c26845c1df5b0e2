/* Motif isomorphism classes: lookup tables from labelled adjacency codes to class ids, the
 * containment matrix for non-induced counts, igraph's isoclass numbers, and drawings. */
#include "motif_internal.h"

#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* igraph's isoclass number of each class id (generated with igraph 1.0.0 Graph.isoclass() over
 * every labelled connected graph; tests/vectors/motif_classes.json holds the same mapping). */
static const uint8_t igraph3[13] = {
    6, 4, 9, 2, 7, 13, 5, 10, 11, 12, 8, 14, 15,
};
static const uint8_t igraph4[199] = {
    76, 24, 92, 41, 13, 77, 96, 47, 103, 19, 82, 176, 7, 25, 93, 29,
    95, 31, 102, 42, 97, 48, 104, 98, 12, 35, 45, 105, 43, 100, 17, 37,
    49, 107, 123, 52, 143, 54, 169, 79, 138, 80, 148, 85, 177, 119, 124, 139,
    66, 67, 110, 151, 70, 145, 152, 112, 181, 199, 3, 14, 78, 56, 58, 115,
    20, 83, 184, 60, 117, 171, 173, 89, 186, 213, 8, 26, 94, 30, 16, 36,
    40, 99, 46, 106, 32, 18, 38, 44, 101, 50, 108, 109, 68, 155, 73, 175,
    114, 81, 161, 86, 178, 63, 121, 140, 51, 64, 125, 126, 141, 128, 129, 130,
    149, 132, 144, 150, 135, 189, 200, 57, 65, 122, 127, 142, 53, 133, 71, 146,
    153, 59, 131, 134, 69, 72, 147, 154, 111, 156, 157, 158, 159, 201, 116, 162,
    163, 164, 165, 192, 202, 168, 55, 170, 87, 180, 88, 185, 113, 21, 61, 118,
    179, 172, 74, 183, 182, 84, 174, 90, 187, 188, 136, 190, 206, 166, 193, 211,
    210, 196, 197, 214, 75, 137, 160, 167, 203, 204, 205, 191, 207, 208, 209, 195,
    194, 212, 91, 198, 215, 216, 217,
};

static const int pair_i[6] = {0, 0, 1, 0, 1, 2};
static const int pair_j[6] = {1, 2, 2, 3, 3, 3};

static nb_motif_tables g_tables;
static pthread_once_t g_once = PTHREAD_ONCE_INIT;

static void int_to_adj(int k, uint32_t c, int adj[4][4])
{
    int p, np = k * (k - 1) / 2;
    memset(adj, 0, sizeof(int) * 16);
    for (p = 0; p < np; p++) {
        adj[pair_i[p]][pair_j[p]] = (int)((c >> (2 * p)) & 1u);
        adj[pair_j[p]][pair_i[p]] = (int)((c >> (2 * p + 1)) & 1u);
    }
}

static uint32_t adj_to_int(int k, int adj[4][4])
{
    uint32_t c = 0;
    int p, np = k * (k - 1) / 2;
    for (p = 0; p < np; p++) {
        if (adj[pair_i[p]][pair_j[p]]) c |= 1u << (2 * p);
        if (adj[pair_j[p]][pair_i[p]]) c |= 1u << (2 * p + 1);
    }
    return c;
}

static int weakly_connected(int k, int adj[4][4])
{
    int seen = 1, changed = 1, i, j;
    while (changed) {
        changed = 0;
        for (i = 0; i < k; i++)
            if (seen >> i & 1)
                for (j = 0; j < k; j++)
                    if (!(seen >> j & 1) && (adj[i][j] || adj[j][i])) {
                        seen |= 1 << j;
                        changed = 1;
                    }
    }
    return seen == (1 << k) - 1;
}

static const int perms3[6][3] = {{0,1,2},{0,2,1},{1,0,2},{1,2,0},{2,0,1},{2,1,0}};

static void perm_list(int k, int perms[24][4], int *count)
{
    int n = 0, a, b, c, d;
    if (k == 3) {
        for (a = 0; a < 6; a++) {
            perms[a][0] = perms3[a][0]; perms[a][1] = perms3[a][1]; perms[a][2] = perms3[a][2];
            perms[a][3] = 3;
        }
        *count = 6;
        return;
    }
    for (a = 0; a < 4; a++)
        for (b = 0; b < 4; b++)
            for (c = 0; c < 4; c++)
                for (d = 0; d < 4; d++)
                    if (a != b && a != c && a != d && b != c && b != d && c != d) {
                        perms[n][0] = a; perms[n][1] = b; perms[n][2] = c; perms[n][3] = d;
                        n++;
                    }
    *count = n;
}

static uint32_t canonical(int k, int adj[4][4], int perms[24][4], int np)
{
    uint32_t best = UINT32_MAX;
    int p, i, j;
    for (p = 0; p < np; p++) {
        uint32_t c = 0;
        for (i = 0; i < k; i++)
            for (j = 0; j < k; j++)
                if (adj[i][j]) c |= 1u << (perms[p][i] * k + perms[p][j]);
        if (c < best) best = c;
    }
    return best;
}

static int find_code(const uint32_t *codes, int n, uint32_t c)
{
    int lo = 0, hi = n - 1;
    while (lo <= hi) {
        int mid = (lo + hi) / 2;
        if (codes[mid] == c) return mid;
        if (codes[mid] < c) lo = mid + 1; else hi = mid - 1;
    }
    return -1;
}

static void build_size(int k, uint8_t *cls, uint32_t *codes, uint32_t *ints, uint32_t *cont, int expected, int *ok)
{
    int perms[24][4], np, adj[4][4], nclass = 0, id;
    uint32_t c, ncodes = 1u << (k * (k - 1));
    static uint32_t canon[4096]; /* only touched inside pthread_once */
    perm_list(k, perms, &np);
    for (c = 0; c < ncodes; c++) {
        int_to_adj(k, c, adj);
        canon[c] = weakly_connected(k, adj) ? canonical(k, adj, perms, np) : UINT32_MAX;
    }
    /* Distinct canonical codes in increasing order (insertion into a sorted array). */
    for (c = 0; c < ncodes; c++) {
        int pos;
        if (canon[c] == UINT32_MAX || find_code(codes, nclass, canon[c]) >= 0) continue;
        if (nclass == expected) { *ok = 0; return; }
        pos = nclass;
        while (pos > 0 && codes[pos - 1] > canon[c]) { codes[pos] = codes[pos - 1]; pos--; }
        codes[pos] = canon[c];
        nclass++;
    }
    if (nclass != expected) { *ok = 0; return; }
    for (c = 0; c < ncodes; c++)
        cls[c] = canon[c] == UINT32_MAX ? 0xFF : (uint8_t)find_code(codes, nclass, canon[c]);
    /* Internal code of the canonical labelling of each class. */
    for (id = 0; id < nclass; id++) {
        int i, j;
        for (i = 0; i < k; i++)
            for (j = 0; j < k; j++)
                adj[i][j] = (int)((codes[id] >> (i * k + j)) & 1u);
        ints[id] = adj_to_int(k, adj);
    }
    /* Containment: every edge subset of class a's canonical graph, classified. */
    for (id = 0; id < nclass; id++) {
        int bits[12], ne = 0, b;
        uint32_t sub, nsub;
        for (b = 0; b < 2 * (k * (k - 1) / 2); b++)
            if (ints[id] >> b & 1u) bits[ne++] = b;
        nsub = 1u << ne;
        for (sub = 1; sub < nsub; sub++) {
            uint32_t code = 0;
            for (b = 0; b < ne; b++)
                if (sub >> b & 1u) code |= 1u << bits[b];
            if (cls[code] != 0xFF) cont[id * nclass + cls[code]]++;
        }
    }
}

static void tables_init(void)
{
    nb_motif_tables *t = &g_tables;
    t->ok = 1;
    build_size(3, t->cls3, t->code3, t->int3, &t->cont3[0][0], NB_MOTIF_NUM_CLASSES3, &t->ok);
    build_size(4, t->cls4, t->code4, t->int4, &t->cont4[0][0], NB_MOTIF_NUM_CLASSES4, &t->ok);
}

NB_HIDDEN const nb_motif_tables *nb_motif_tables_get(void)
{
    pthread_once(&g_once, tables_init);
    return &g_tables;
}

int nb_motif_num_classes(int size)
{
    return size == 3 ? NB_MOTIF_NUM_CLASSES3 : size == 4 ? NB_MOTIF_NUM_CLASSES4 : 0;
}

int nb_motif_num_motifs(int size)
{
    return size == 0 ? NB_MOTIF_NUM_CLASSES3 + NB_MOTIF_NUM_CLASSES4 : nb_motif_num_classes(size);
}

nb_status nb_motif_class_info(int size, int id, nb_motif_class *out, char *msg, size_t msg_size)
{
    const nb_motif_tables *t;
    int adj[4][4], i, j;
    uint32_t code;
    if (!out || id < 0 || id >= nb_motif_num_classes(size)) return (!out) ? nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_class_info: out is NULL")
                     : nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_class_info: no such class (size %d, id %d)", size, id);
    t = nb_motif_tables_get();
    code = size == 3 ? t->code3[id] : t->code4[id];
    out->size = size;
    out->id = id;
    out->code = code;
    out->igraph_isoclass = size == 3 ? igraph3[id] : igraph4[id];
    out->num_edges = 0;
    out->num_mutual = 0;
    for (i = 0; i < size; i++)
        for (j = 0; j < size; j++)
            adj[i][j] = (int)((code >> (i * size + j)) & 1u);
    for (i = 0; i < size; i++)
        for (j = 0; j < size; j++) {
            out->num_edges += adj[i][j];
            if (i < j && adj[i][j] && adj[j][i]) out->num_mutual++;
        }
    return NB_OK;
}

int nb_motif_class_of_code(int size, uint32_t code)
{
    const nb_motif_tables *t;
    int adj[4][4], i, j, cls;
    if (size != 3 && size != 4) return -1;
    if (code >> (size * size)) return -1;
    for (i = 0; i < size; i++) {
        if (code >> (i * size + i) & 1u) return -1;
        for (j = 0; j < size; j++)
            adj[i][j] = (int)((code >> (i * size + j)) & 1u);
    }
    t = nb_motif_tables_get();
    cls = size == 3 ? t->cls3[adj_to_int(3, adj)] : t->cls4[adj_to_int(4, adj)];
    return cls == 0xFF ? -1 : cls;
}

int nb_motif_class_of_igraph(int size, int isoclass)
{
    int id, n = nb_motif_num_classes(size);
    const uint8_t *tab = size == 3 ? igraph3 : igraph4;
    for (id = 0; id < n; id++)
        if (tab[id] == isoclass) return id;
    return -1;
}

uint32_t nb_motif_containment(int size, int a, int b)
{
    const nb_motif_tables *t;
    int n = nb_motif_num_classes(size);
    if (a < 0 || b < 0 || a >= n || b >= n) return 0;
    t = nb_motif_tables_get();
    return size == 3 ? t->cont3[a][b] : t->cont4[a][b];
}

/* ---------------------------------------------------------------- drawings */

typedef struct sbuf {
    char  *buf;
    size_t size, len;
} sbuf;

static void sb_printf(sbuf *s, const char *fmt, ...) NB_PRINTF(2, 3);
static void sb_printf(sbuf *s, const char *fmt, ...)
{
    va_list ap;
    int n;
    char *dst = NULL;
    size_t room = 0;
    nb_c_numeric cn; /* SVG coordinates use '.' whatever the host's locale */
    if (s->buf && s->len < s->size) { dst = s->buf + s->len; room = s->size - s->len; }
    nb_c_numeric_enter(&cn);
    va_start(ap, fmt);
    n = vsnprintf(dst, room, fmt, ap);
    va_end(ap);
    nb_c_numeric_leave(&cn);
    if (n > 0) s->len += (size_t)n;
}

/* Caption with the characters that are special in XML (xml != 0) or in a DOT string escaped. */
static void sb_escaped(sbuf *s, const char *text, int xml)
{
    for (; *text; text++) {
        char c = *text;
        if (xml && c == '&') sb_printf(s, "&amp;");
        else if (xml && c == '<') sb_printf(s, "&lt;");
        else if (xml && c == '>') sb_printf(s, "&gt;");
        else if (xml && c == '"') sb_printf(s, "&quot;");
        else if (!xml && (c == '"' || c == '\\')) sb_printf(s, "\\%c", c);
        else if ((unsigned char)c < 0x20) sb_printf(s, " ");
        else sb_printf(s, "%c", c);
    }
}

static nb_status sb_finish(sbuf *s, size_t *needed)
{
    if (needed) *needed = s->len;
    if (s->len < s->size) return NB_OK;
    if (s->buf && s->size > 0) s->buf[s->size - 1] = '\0';
    return NB_ERR_BUFFER;
}

static int class_adj(int size, int id, int adj[4][4])
{
    nb_motif_class info;
    int i, j;
    if (nb_motif_class_info(size, id, &info, NULL, 0) != NB_OK) return 0;
    for (i = 0; i < size; i++)
        for (j = 0; j < size; j++)
            adj[i][j] = (int)((info.code >> (i * size + j)) & 1u);
    return 1;
}

nb_status nb_motif_class_dot(int size, int id, const char *caption, char *buf, size_t buf_size, size_t *needed, char *msg, size_t msg_size)
{
    sbuf s;
    int adj[4][4], i, j;
    nb_motif_class info;
    if (!class_adj(size, id, adj) || (!buf && buf_size > 0)) return (buf || !buf_size) ? nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_class_dot: no such class (size %d, id %d)", size, id)
                     : nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_class_dot: buf is NULL with buf_size > 0");
    nb_motif_class_info(size, id, &info, NULL, 0);
    s.buf = buf; s.size = buf_size; s.len = 0;
    sb_printf(&s, "digraph motif%d_%d {\n  // %d-node class id %d, code %u, igraph isoclass %d\n",
              size, id, size, id, (unsigned)info.code, info.igraph_isoclass);
    sb_printf(&s, "  graph [layout=circo, fontname=\"Helvetica\"");
    if (caption) { sb_printf(&s, ", label=\""); sb_escaped(&s, caption, 0); sb_printf(&s, "\", labelloc=b"); }
    sb_printf(&s, "];\n  node [shape=circle, style=filled, fillcolor=black, label=\"\", width=0.25];\n");
    sb_printf(&s, "  edge [arrowsize=0.7];\n");
    for (i = 0; i < size; i++) sb_printf(&s, "  n%d;\n", i);
    for (i = 0; i < size; i++)
        for (j = 0; j < size; j++)
            if (adj[i][j]) sb_printf(&s, "  n%d -> n%d;\n", i, j);
    sb_printf(&s, "}\n");
    if (sb_finish(&s, needed) != NB_OK)
        return nb_fail(msg, msg_size, NB_ERR_BUFFER, "nb_motif_class_dot: %zu bytes given, %zu needed", buf_size, s.len + 1);
    return NB_OK;
}

nb_status nb_motif_class_svg(int size, int id, const char *caption, char *buf, size_t buf_size, size_t *needed, char *msg, size_t msg_size)
{
    static const double pos3[3][2] = {{80, 28}, {28, 118}, {132, 118}};
    static const double pos4[4][2] = {{32, 32}, {128, 32}, {128, 128}, {32, 128}};
    const double (*pos)[2] = size == 3 ? pos3 : pos4;
    const double r = 9.0, head = 7.0;
    sbuf s;
    int adj[4][4], i, j;
    nb_motif_class info;
    if (!class_adj(size, id, adj) || (!buf && buf_size > 0)) return (buf || !buf_size) ? nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_class_svg: no such class (size %d, id %d)", size, id)
                     : nb_fail(msg, msg_size, NB_ERR_INVALID_ARG, "nb_motif_class_svg: buf is NULL with buf_size > 0");
    nb_motif_class_info(size, id, &info, NULL, 0);
    s.buf = buf; s.size = buf_size; s.len = 0;
    sb_printf(&s, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"160\" height=\"180\" viewBox=\"0 0 160 180\">\n"
                  "<title>%d-node motif, class id %d, code %u, igraph isoclass %d</title>\n"
                  "<defs><marker id=\"a\" markerWidth=\"8\" markerHeight=\"8\" refX=\"1\" refY=\"4\" orient=\"auto\" "
                  "markerUnits=\"userSpaceOnUse\"><path d=\"M0,0 L8,4 L0,8 z\" fill=\"black\"/></marker></defs>\n"
                  "<rect width=\"160\" height=\"180\" fill=\"white\"/>\n",
              size, id, (unsigned)info.code, info.igraph_isoclass);
    for (i = 0; i < size; i++)
        for (j = 0; j < size; j++) {
            double dx, dy, len, ux, uy, nx, ny, off;
            if (!adj[i][j]) continue;
            dx = pos[j][0] - pos[i][0];
            dy = pos[j][1] - pos[i][1];
            len = sqrt(dx * dx + dy * dy);
            ux = dx / len; uy = dy / len;
            nx = -uy; ny = ux;
            off = adj[j][i] ? 4.0 : 0.0; /* a mutual pair: two parallel arrows */
            sb_printf(&s, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\" stroke-width=\"1.6\" "
                          "marker-end=\"url(#a)\"/>\n",
                      pos[i][0] + ux * r + nx * off, pos[i][1] + uy * r + ny * off,
                      pos[j][0] - ux * (r + head) + nx * off, pos[j][1] - uy * (r + head) + ny * off);
        }
    for (i = 0; i < size; i++)
        sb_printf(&s, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"white\" stroke=\"black\" stroke-width=\"1.6\"/>\n",
                  pos[i][0], pos[i][1], r);
    if (caption) {
        sb_printf(&s, "<text x=\"80\" y=\"168\" font-family=\"Helvetica,Arial,sans-serif\" font-size=\"13\" "
                      "text-anchor=\"middle\">");
        sb_escaped(&s, caption, 1);
        sb_printf(&s, "</text>\n");
    }
    sb_printf(&s, "</svg>\n");
    if (sb_finish(&s, needed) != NB_OK)
        return nb_fail(msg, msg_size, NB_ERR_BUFFER, "nb_motif_class_svg: %zu bytes given, %zu needed", buf_size, s.len + 1);
    return NB_OK;
}
