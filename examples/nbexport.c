/* nbexport: writes an evolved controller genome as standalone C99 (a source file and its header
 * that need only libm) for a microcontroller toolchain or any host program.
 *
 * usage: nbexport GENOME -o controller.c [--header controller.h] [--prefix nbc_] [--float] [--morph NAME]
 *   GENOME      a genome or champion JSON file (11 inputs, 13 with the clock, 14 with the vestibular
 *               sense, 16 with both; 4 outputs; with the vestibular sense the generated sensors are
 *               19 values, the waist's roll, pitch and yaw appended)
 *   -o FILE     the source file to write
 *   --header F  the header (default: FILE with .c replaced by .h)
 *   --prefix P  prefix of every generated name (default nbc_)
 *   --float     float32 arithmetic (default double: bit-identical to nb_controller_step)
 *   --morph N   also bake in the sensor scales of morphology N as <prefix>default_scales (default:
 *               the morphology a champion file records; a plain genome gets no default scales)
 *   --filter-tau S  the controller's output filter time constant, s (default: the output_tau_s and
 *               control period a champion file records; a plain genome: 0, none)
 *   --clock-hz HZ   the controller's clock, Hz (genomes with the clock only; default: the clock_hz a
 *               champion file records; a plain genome: 0, the phase held at 0)
 *   --clock-reset 0|1  phase resetting: 1 = a foot strike restarts the clock (genomes with the clock;
 *               default: the clock_reset a champion file records; a plain genome: 0, a free clock)
 *   --ankle-offset-range R  the ankles' offsets' span, written as <PREFIX>ANKLE_OFFSET_RANGE for the host
 *               (6-output genomes; default: the biped.ankle_offset_range a champion file records, else 1) */
#include "neatbiped/neatbiped.h"
#include "neatbiped/export.h"
#include "cli.h"

#include <stdio.h>
#include <string.h>

static int usage(FILE *f)
{
    fprintf(f, "usage: nbexport GENOME -o controller.c [--header controller.h] [--prefix nbc_] [--float] [--morph NAME]\n"
               "Writes the controller of GENOME (11 inputs, 13 with the clock, 14 with the vestibular sense, 16 with\n"
               "both, 25 or 31 with gated inputs; 4 or 6 outputs) as standalone C99 needing only libm (with the vestibular sense its sensors are 19\n"
               "values: the waist's roll, pitch and yaw after com_vel).\n"
               "  --header F  the header (default: the source name with .c replaced by .h)\n"
               "  --prefix P  prefix of every generated name (default nbc_)\n"
               "  --float     float32 arithmetic (default double: bit-identical to nb_controller_step)\n"
               "  --morph N   bake in morphology N's sensor scales as <prefix>default_scales (default: the\n"
               "              morphology a champion file records; a plain genome gets none)\n"
               "  --filter-tau S  output filter time constant, s, at a 0.07 s period (default: the output_tau_s and\n"
               "              control_period_s a champion file records; a plain genome: 0, no filter)\n"
               "  --clock-hz HZ   the controller's clock (sin and cos of its phase: inputs 11 and 12 of a 13- or 16-input\n"
               "              genome), Hz in [0, 10] (default: the clock_hz a champion file records; a plain\n"
               "              genome: 0, the phase held at 0)\n"
               "  --clock-reset 0|1  phase resetting: 1 = a foot strike restarts the clock, the right foot's at phase\n"
               "              0, the left's at half a cycle (genomes with the clock; default: the clock_reset a champion\n"
               "              file records; a plain genome: 0, a free clock)\n"
               "  --ankle-offset-range R  the span of the ankles' offsets, a share of their half-range in (0, 1],\n"
               "              written as <PREFIX>ANKLE_OFFSET_RANGE for the host (6-output genomes; default: the\n"
               "              biped.ankle_offset_range a champion file records; a plain genome: 1)\n");
    return f == stdout ? 0 : 2;
}

int main(int argc, char **argv)
{
    const char *genome = NULL, *out = NULL, *header = NULL, *morph_name = NULL;
    nb_export_options opt;
    nb_controller_scales scales;
    const nb_genome *g = NULL;
    nb_morph morph;
    char msg[512] = "", champ_morph[64];
    double filter_tau = -1, clock_hz = -1, ankle_range = -1;
    nb_champion *champ = NULL;
    const nb_trial_config *rec;
    long clock_reset = -1;
    int i;

    nb_export_options_default(&opt);
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
#define NEEDV if (!v) { fprintf(stderr, "nbexport: %s needs a value\n", a); return 2; } i++
        if (!strcmp(a, "-o") || !strcmp(a, "--output")) { NEEDV; out = v; }
        else if (!strcmp(a, "--header")) { NEEDV; header = v; }
        else if (!strcmp(a, "--prefix")) { NEEDV; opt.prefix = v; }
        else if (!strcmp(a, "--morph")) { NEEDV; morph_name = v; }
        else if (!strcmp(a, "--filter-tau")) { NEEDV; if (cli_double(a, v, 0, 10, &filter_tau)) return 2; }
        else if (!strcmp(a, "--clock-hz")) { NEEDV; if (cli_double(a, v, 0, 10, &clock_hz)) return 2; }
        else if (!strcmp(a, "--clock-reset")) { NEEDV; if (cli_long(a, v, 0, 1, &clock_reset)) return 2; }
        else if (!strcmp(a, "--ankle-offset-range")) {
            NEEDV;
            if (cli_double(a, v, 0, 1, &ankle_range)) return 2;
            if (!(ankle_range > 0)) { fprintf(stderr, "nbexport: --ankle-offset-range: %s is not in (0, 1]\n", v); return 2; }
        }
        else if (!strcmp(a, "--float")) opt.precision = NB_EXPORT_FLOAT;
        else if (!strcmp(a, "--double")) opt.precision = NB_EXPORT_DOUBLE;
        else if (!strcmp(a, "-h") || !strcmp(a, "--help")) return usage(stdout);
        else if (a[0] == '-' && a[1]) { fprintf(stderr, "nbexport: unknown option '%s'\n", a); return usage(stderr); }
        else if (!genome) genome = a;
        else { fprintf(stderr, "nbexport: one genome at a time ('%s')\n", a); return 2; }
#undef NEEDV
    }
    if (!genome) { fprintf(stderr, "nbexport: no GENOME given\n"); return usage(stderr); }
    if (!out) { fprintf(stderr, "nbexport: -o FILE is missing: the C source to write\n"); return usage(stderr); }
    /* the file is read once (a pipe works): the genome and the morphology a champion records */
    if (nb_champion_load(genome, &champ, msg, sizeof msg) != NB_OK) {
        fprintf(stderr, "nbexport: %s\n", msg);
        return 1;
    }
    g = nb_champion_genome(champ);
    rec = nb_champion_trial(champ);
    if (!morph_name && nb_champion_morph(champ)) {
        snprintf(champ_morph, sizeof champ_morph, "%s", nb_champion_morph(champ));
        morph_name = champ_morph;
    }
    opt.filter_tau_s = filter_tau >= 0 ? filter_tau : rec ? rec->output_tau_s : 0.0;
    opt.clock_hz = clock_hz >= 0 ? clock_hz : rec ? rec->clock_hz : 0.0;
    opt.clock_reset = clock_reset >= 0 ? (int)clock_reset : rec ? rec->clock_reset : 0;
    opt.ankle_offset_range = ankle_range > 0 ? ankle_range : rec ? rec->biped.ankle_offset_range : 1.0;
    opt.period_s = rec ? rec->control_period_s : 0.07;
    if (morph_name) {
        if (nb_morph_from_name(morph_name, &morph, msg, sizeof msg) != NB_OK ||
            nb_controller_scales_for(&morph, &scales, msg, sizeof msg) != NB_OK) {
            fprintf(stderr, "nbexport: %s\n", msg);
            nb_champion_destroy(champ);
            return 2;
        }
        opt.scales = &scales;
    }
    if (nb_controller_export_c(g, out, header, &opt, msg, sizeof msg) != NB_OK) {
        fprintf(stderr, "nbexport: %s: %s\n", genome, msg);
        nb_champion_destroy(champ);
        return 1;
    }
    {
        char filt[64] = "no output filter", clk[128] = "";
        int clock = 0, vest = 0;
        if (opt.filter_tau_s > 0) snprintf(filt, sizeof filt, "output filter tau %g s", opt.filter_tau_s);
        nb_controller_inputs_layout_gated(nb_genome_num_inputs(g), &clock, &vest, NULL, NULL, 0);   /* the export checked the count */
        if (clock) {
            if (opt.clock_hz > 0) snprintf(clk, sizeof clk, ", clock %g Hz", opt.clock_hz);
            else snprintf(clk, sizeof clk, ", clock held at phase 0 (clock_hz 0)");
            if (opt.clock_reset) snprintf(clk + strlen(clk), sizeof clk - strlen(clk), ", reset by foot strikes");
        }
        if (vest) snprintf(clk + strlen(clk), sizeof clk - strlen(clk), ", vestibular sense (19 sensor values)");
        printf("nbexport: %s -> %s (%d neurons, %d connections, %s, %s%s, %s%s)\n", genome, out, nb_genome_num_nodes(g),
               nb_genome_num_conns(g), opt.precision == NB_EXPORT_FLOAT ? "float32" : "double",
               morph_name ? "default scales of " : "no default scales", morph_name ? morph_name : "", filt, clk);
    }
    nb_champion_destroy(champ);
    return 0;
}
