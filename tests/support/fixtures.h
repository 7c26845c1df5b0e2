/* Fixtures shared by the Check suites: a scratch folder per suite and grown test genomes. */
#ifndef NB_TEST_FIXTURES_H
#define NB_TEST_FIXTURES_H

#include <stdint.h>
#include "neatbiped/neatbiped.h"

/* A fresh folder /tmp/nb_<tag>_XXXXXX (tag at most 20 characters); exits the test program if it
 * cannot be made. Use as an unchecked fixture: nb_test_dir_make("x") in setup, nb_test_dir_remove
 * in teardown (run in the parent, so the folder goes even after a failure). */
void nb_test_dir_make(const char *tag);
void nb_test_dir_remove(void);
/* The folder made by nb_test_dir_make. */
const char *nb_test_dir(void);
/* "<folder>/<name>" in one of 4 rotating static buffers. */
const char *nb_test_in_dir(const char *name);

/* A population of 32 controller-shaped genomes (NB_CONTROLLER_NUM_INPUTS / _OUTPUTS) grown for
 * `gens` generations with fitness = structure size, so its genomes have hidden neurons, recurrent
 * connections and self-loops. Deterministic. Caller destroys. */
nb_pop *nb_test_grown_pop(uint64_t seed, int gens);
/* The genome with the most connections of nb_test_grown_pop(seed, gens); gens = 0: a minimal
 * controller genome. Caller destroys. */
nb_genome *nb_test_grown_genome(uint64_t seed, int gens);
/* As nb_test_grown_genome with num_inputs network inputs (NB_CONTROLLER_NUM_INPUTS + NB_CONTROLLER_NUM_CLOCK_INPUTS: a genome with
 * the controller's clock inputs). */
nb_genome *nb_test_grown_genome_inputs(uint64_t seed, int gens, int num_inputs);
/* As nb_test_grown_genome_inputs with num_outputs outputs (6: a controller with the ankles). */
nb_genome *nb_test_grown_genome_shape(uint64_t seed, int gens, int num_inputs, int num_outputs);

/* Runs a shell command; its standard output (and whatever the command redirects there) into *out
 * (NUL-terminated, caller frees). Returns the exit status, or -1 if it did not exit normally. */
int nb_test_capture(const char *cmd, char **out);

/* Sets LC_NUMERIC to a locale with a decimal comma (de_DE.UTF-8, fr_FR.UTF-8; `make deps`
 * generates de_DE.UTF-8) and returns 1, or prints that the check is skipped and returns 0.
 * nb_test_c_numeric() goes back to "C". */
int nb_test_decimal_comma(const char *what);
void nb_test_c_numeric(void);

/* A file's whole text (nb_free it); fails the test if it cannot be read. */
char *nb_test_slurp(const char *path);
/* DIR/stats.csv without its two timing columns (evals/s, s/gen), for comparing runs (free it). */
char *nb_test_stats_no_timing(const char *dir);
/* The same for a stats file at path. */
char *nb_test_stats_file_no_timing(const char *path);

/* The folder of the programs under test: $NB_BIN, else build/bin. */
const char *nb_test_bin(void);
/* Runs cmd (sh -c) with every "@" replaced by nb_test_bin(); returns system()'s status. */
int nb_test_sh(const char *cmd);

/* Asserts that nb_trial_config_validate refuses tc with NB_ERR_INVALID_ARG and a message holding both
 * a and b (the field and its value, say). */
void nb_test_trial_config_refused(const nb_trial_config *tc, const char *a, const char *b);

#endif
