/// @file document.h
/// The two documents a run leaves behind, owned by the library (docs/formats.md):
///   - a champion ("neatbiped.champion", version 1): a genome with what produced it (provenance),
///     the trial settings it was judged with, its morphology's name and the result it walked;
///   - a run checkpoint ("neatbiped.evolve_checkpoint", version 1): a population, the run's own
///     state (seed, wall time, evaluations, its champion so far, target generations) and the trial
///     settings, in one file, so a resume continues bit for bit.
/// Every double is written with %.17g ('.' as the decimal point whatever the locale) and reads back
/// to the same bits; a document with a duplicate member is refused; errors name the file (or
/// "champion JSON" / "checkpoint JSON" for text), the field and the value. Saving is atomic (io.h).
/// Loading a document and saving it again gives the same bytes, for documents this library wrote.
#ifndef NEATBIPED_DOCUMENT_H
#define NEATBIPED_DOCUMENT_H

#include "neatbiped/common.h"
#include "neatbiped/neat.h"
#include "neatbiped/novelty.h"
#include "neatbiped/trial.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Schema name and version of a champion document.
#define NB_CHAMPION_SCHEMA "neatbiped.champion"
#define NB_CHAMPION_SCHEMA_VERSION 1
/// Schema name and version of a run checkpoint (the population's own document, "neatbiped.checkpoint",
/// is its "population" member).
#define NB_RUN_CHECKPOINT_SCHEMA "neatbiped.evolve_checkpoint"
#define NB_RUN_CHECKPOINT_SCHEMA_VERSION 1
/// Longest morphology name a document may record (bytes, without the NUL; nb_morph's name field).
#define NB_DOCUMENT_MORPH_MAX 63

/* ---------------------------------------------------------------- champion */

/// A champion: a genome and, each optional, provenance, result, trial settings and morphology name.
/// Opaque; create/load/from_json return one the caller owns (nb_champion_destroy).
typedef struct nb_champion nb_champion;

/// What produced a champion. In nb_champion_provenance's answer the strings belong to the champion
/// (valid until it is changed or destroyed); NULL = not recorded. nb_champion_set_provenance copies.
typedef struct nb_provenance {
    const char *command;   ///< the command line of the run, then " ; resumed: ..." per resume
    uint64_t seed;         ///< the run's seed (a decimal string in JSON: 64 bits do not fit a double)
    int generation;        ///< the generation the champion belongs to (-1: not recorded)
    double wall_time_s;    ///< wall time the run had spent when the champion was found
    int64_t evaluations;   ///< trials run until then (0 .. 2^53)
    const char *library;   ///< nb_version() of the writer
    const char *build;     ///< nb_build_id() of the writer (files before it was recorded: NULL)
} nb_provenance;

/// What a champion walked in its unassisted re-run. Plain data.
typedef struct nb_champion_result {
    double distance_m;             ///< forward travel d (nb_trial_result's distance_m)
    double duration_s;             ///< simulated time when the trial ended
    nb_termination termination;    ///< why it ended (JSON: nb_termination_str's name)
    double harness;                ///< harness strength of that trial (evolve: 0)
    double fitness_in_generation;  ///< the fitness it scored in its generation (with that generation's harness)
    /// The unassisted fitness it was judged by (evolve: its judge's mean over the run's own pushes and noise,
    /// trial.judge_trials; without noise the trial's fitness); NaN when not recorded (JSON "fitness", absent
    /// from files written before session 17, and not written when NaN). Appended after fitness_in_generation.
    double fitness;
} nb_champion_result;

/// A champion holding a copy of g and nothing else. Caller owns *out (NULL on error).
NB_API nb_status nb_champion_create(const nb_genome *g, nb_champion **out, char *msg, size_t msg_size);
/// NULL-safe.
NB_API void nb_champion_destroy(nb_champion *c);
/// Borrowed genome (valid while c lives); NULL if c is NULL.
NB_API const nb_genome *nb_champion_genome(const nb_champion *c);
/// The morphology's name recorded ("female-p50"), or NULL if none (a plain genome file).
NB_API const char *nb_champion_morph(const nb_champion *c);
/// The trial settings recorded (borrowed, valid until c changes), or NULL if none.
NB_API const nb_trial_config *nb_champion_trial(const nb_champion *c);
/// The provenance recorded (borrowed, valid until c changes), or NULL if none.
NB_API const nb_provenance *nb_champion_provenance(const nb_champion *c);
/// The result recorded (borrowed, valid until c changes), or NULL if none.
NB_API const nb_champion_result *nb_champion_result_get(const nb_champion *c);
/// Runs the champion's genome once, in one call: on its recorded body (nb_morph_from_name of
/// nb_champion_morph) with its recorded trial settings (the defaults when none are recorded), at
/// harness strength harness in [0, 1] (0: how its result was measured). NB_ERR_NOT_FOUND when no
/// morphology is recorded. The same numbers as nb_trial_run with those arguments.
NB_API nb_status nb_champion_run(const nb_champion *c, double harness, nb_trial_result *out, char *msg, size_t msg_size);
/// Records a morphology name (at most NB_DOCUMENT_MORPH_MAX bytes; NULL removes it). Not looked up:
/// nb_morph_from_name says whether the library knows it.
NB_API nb_status nb_champion_set_morph(nb_champion *c, const char *morph, char *msg, size_t msg_size);
/// Records the trial settings (copied; checked with nb_trial_config_validate; NULL removes them).
NB_API nb_status nb_champion_set_trial(nb_champion *c, const nb_trial_config *trial, char *msg, size_t msg_size);
/// Records the provenance (strings copied; NULL strings are not recorded; NULL removes it).
NB_API nb_status nb_champion_set_provenance(nb_champion *c, const nb_provenance *p, char *msg, size_t msg_size);
/// Records the result (copied; finite numbers, fitness finite or NaN: not recorded; NULL removes it).
NB_API nb_status nb_champion_set_result(nb_champion *c, const nb_champion_result *r, char *msg, size_t msg_size);

/// Champion from JSON text: a champion document, or any document nb_genome_from_json reads (a plain
/// genome: no provenance, result or trial). The morphology is "provenance"."morph", else a top-level
/// "morph". The trial settings are read with nb_trial_config_from_recorded_json (a file that predates
/// a field gets the value it ran with) and must pass nb_trial_config_validate. Caller owns *out.
NB_API nb_status nb_champion_from_json(const char *json, nb_champion **out, char *msg, size_t msg_size);
/// nb_champion_from_json on a file's text (read once: a pipe works); errors name the file.
NB_API nb_status nb_champion_load(const char *path, nb_champion **out, char *msg, size_t msg_size);
/// The champion document (caller frees with nb_free): schema, version, then provenance, result,
/// trial and genome, each that is recorded, with "morph" inside "provenance" (a top-level "morph"
/// when there is no provenance).
NB_API nb_status nb_champion_to_json(const nb_champion *c, char **json, char *msg, size_t msg_size);
/// nb_champion_to_json's text written atomically to path.
NB_API nb_status nb_champion_save(const nb_champion *c, const char *path, char *msg, size_t msg_size);

/* ---------------------------------------------------------------- run checkpoint */

/// A run checkpoint: a population (owned by the checkpoint), the trial settings, the morphology's
/// name, the run's command line and its state. Opaque; caller owns what create/load return.
typedef struct nb_checkpoint nb_checkpoint;

/// The state of an evolution run beside its population (JSON member "evolve"). Plain data.
typedef struct nb_run_state {
    uint64_t seed;                  ///< the run's seed (decimal string in JSON)
    double wall_time_s;             ///< wall time spent by earlier runs of this folder, s (0 .. 1e15)
    int64_t evaluations;            ///< trials run so far (0 .. 2^53)
    int gens;                       ///< the generation the run stops at (1 .. 1e8; files without it: 500)
    int checkpoint_every;           ///< generations between checkpoints (1 .. 1e6; files without it: 1)
    int champion_generation;        ///< generation of the run's champion, -1 if none yet (< the population's generation)
    double champion_distance_m;     ///< the champion's unassisted distance
    double champion_duration_s;     ///< the champion's unassisted trial length (>= 0)
    double champion_fitness_in_generation; ///< its fitness in its generation
    /// Its unassisted fitness: what evolve picks the champion by when the trial's upright_weight > 0 or
    /// bodies > 1 (else by the distance). Files without it (written before it existed): 0.
    double champion_fitness;
    nb_termination champion_termination;   ///< why its trial ended (JSON "" when there is no champion)
} nb_run_state;

/// A fresh run state: seed 0, gens 500, checkpoint_every 1, no champion (-1), every other field 0.
NB_API void nb_run_state_default(nb_run_state *rs);
/// A checkpoint of pop, which it takes over on success (the caller keeps pop on error), with the
/// trial settings (copied, validated), the morphology name (required, at most NB_DOCUMENT_MORPH_MAX
/// bytes) and nb_run_state_default's state. Caller owns *out.
NB_API nb_status nb_checkpoint_create(nb_pop *pop, const nb_trial_config *trial, const char *morph, nb_checkpoint **out,
                                      char *msg, size_t msg_size);
/// NULL-safe; destroys the population too.
NB_API void nb_checkpoint_destroy(nb_checkpoint *ck);
/// The population (borrowed: valid while ck lives; the caller may advance it). NULL if ck is NULL.
NB_API nb_pop *nb_checkpoint_pop(nb_checkpoint *ck);
/// Borrowed trial settings; NULL if ck is NULL.
NB_API const nb_trial_config *nb_checkpoint_trial(const nb_checkpoint *ck);
/// Borrowed morphology name; NULL if ck is NULL.
NB_API const char *nb_checkpoint_morph(const nb_checkpoint *ck);
/// Borrowed command line ("" if none recorded); NULL if ck is NULL.
NB_API const char *nb_checkpoint_command(const nb_checkpoint *ck);
/// Borrowed run state (valid until ck changes); NULL if ck is NULL.
NB_API const nb_run_state *nb_checkpoint_run_state(const nb_checkpoint *ck);
/// Replaces the command line (copied; valid UTF-8 is the caller's concern).
NB_API nb_status nb_checkpoint_set_command(nb_checkpoint *ck, const char *command, char *msg, size_t msg_size);
/// Replaces the run state (checked against the ranges above; the champion's generation is checked
/// against the population's when the checkpoint is written and read).
NB_API nb_status nb_checkpoint_set_run_state(nb_checkpoint *ck, const nb_run_state *rs, char *msg, size_t msg_size);

/// The novelty archive of a run that searches for novelty (trial.novelty_weight > 0; JSON member
/// "novelty", nb_novelty_to_json's object), borrowed while ck lives; NULL if the checkpoint has none.
NB_API nb_novelty *nb_checkpoint_novelty(nb_checkpoint *ck);
/// Gives the checkpoint an archive, which it takes over (destroying the one it had; NULL: none).
NB_API nb_status nb_checkpoint_set_novelty(nb_checkpoint *ck, nb_novelty *archive, char *msg, size_t msg_size);

/// Checkpoint from JSON text: "schema", "version", "evolve" (at least "seed" and "morph"; fields
/// absent from older files take nb_run_state_default's values), "trial" (read with
/// nb_trial_config_from_recorded_json) and "population" (read as nb_pop_from_json reads it).
/// Caller owns *out (NULL on error).
NB_API nb_status nb_checkpoint_from_json(const char *json, nb_checkpoint **out, char *msg, size_t msg_size);
/// nb_checkpoint_from_json on a file's text (read once); errors name the file.
NB_API nb_status nb_checkpoint_load(const char *path, nb_checkpoint **out, char *msg, size_t msg_size);
/// The checkpoint document, on one line (caller frees with nb_free).
NB_API nb_status nb_checkpoint_to_json(const nb_checkpoint *ck, char **json, char *msg, size_t msg_size);
/// nb_checkpoint_to_json's text written atomically to path (a failed save leaves the old file).
NB_API nb_status nb_checkpoint_save(const nb_checkpoint *ck, const char *path, char *msg, size_t msg_size);

#ifdef __cplusplus
}
#endif
#endif
