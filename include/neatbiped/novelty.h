/// @file novelty.h
/// Novelty search (Lehman & Stanley 2011, "Abandoning objectives: evolution through the search for
/// novelty alone", Evolutionary Computation 19(2)): an individual's novelty is the mean distance of its
/// behaviour to its k nearest neighbours among the generation's other behaviours and an archive of
/// earlier ones. Blended with the fitness (Cuccu & Gomez 2011, "When novelty is not enough": a
/// weighted sum of the two normalized scores), it keeps a population searching past the first local
/// optimum. Generic over behaviours (vectors of dims doubles); the walking trial's is its centre of
/// mass's path, sampled once a second (nb_trial_result_behaviour). evolve uses it with
/// trial.novelty_weight > 0 (docs/model.md); a checkpoint keeps the archive (nb_checkpoint_novelty).
/// Deterministic: the same behaviours in the same order give the same bits.
#ifndef NEATBIPED_NOVELTY_H
#define NEATBIPED_NOVELTY_H

#include "neatbiped/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/// Most values one behaviour may have.
#define NB_NOVELTY_MAX_DIMS 4096
/// Most values (capacity x dims) one archive may hold: 10^8, 800 MB.
#define NB_NOVELTY_MAX_VALUES 100000000
/// Most neighbours a novelty score may average over (nb_novelty_score's k).
#define NB_NOVELTY_MAX_K 256

/// An archive of behaviours (opaque): at most capacity of them, the oldest dropped first.
typedef struct nb_novelty nb_novelty;

/// An empty archive of behaviours of dims values (1 .. NB_NOVELTY_MAX_DIMS), holding at most capacity
/// (0 .. 10^6; 0: none is kept, novelty is then measured within the generation; capacity x dims at most
/// NB_NOVELTY_MAX_VALUES, allocated here). Caller owns *out.
NB_API nb_status nb_novelty_create(int dims, int capacity, nb_novelty **out, char *msg, size_t msg_size);
/// NULL-safe.
NB_API void nb_novelty_destroy(nb_novelty *a);
NB_API int nb_novelty_dims(const nb_novelty *a);      ///< values per behaviour; 0 if a is NULL
NB_API int nb_novelty_capacity(const nb_novelty *a);  ///< most behaviours kept; 0 if a is NULL
NB_API int nb_novelty_size(const nb_novelty *a);      ///< behaviours held now; 0 if a is NULL
/// Behaviour i of the archive (0 the oldest .. size - 1), dims values (borrowed until the archive
/// changes); NULL out of range.
NB_API const double *nb_novelty_entry(const nb_novelty *a, int i);

/// The novelty of each of n behaviours (n x dims values, row after row) into novelty[n]: the mean
/// Euclidean distance to its k (1 .. NB_NOVELTY_MAX_K) nearest among the other n - 1 and the archive's
/// (fewer if there are fewer; 0 if there are none). Values must be finite. No allocation: O(n (n +
/// size) dims).
NB_API nb_status nb_novelty_score(const nb_novelty *a, const double *behaviours, int n, int k, double *novelty,
                                  char *msg, size_t msg_size);
/// Adds the count most novel of the n behaviours (novelty as nb_novelty_score gave it; equal novelty:
/// the lower index first) to the archive, dropping the oldest beyond its capacity. count 0 .. n; values
/// must be finite (a non-finite one is refused, named, and the archive left as it was).
NB_API nb_status nb_novelty_add(nb_novelty *a, const double *behaviours, const double *novelty, int n, int count,
                                char *msg, size_t msg_size);

/// out[i] = base + (1 - weight) f'(i) + weight n'(i), with f' and n' the fitness and novelty scaled
/// to [0, 1] over the n individuals ((x - min) / (max - min); 0 for all when they are all equal).
/// weight in [0, 1] (1: novelty alone, Lehman & Stanley's); base >= 0 (evolve: k_d epsilon, so every
/// score is positive). Inputs must be finite. The scores of different generations are not comparable
/// (evolve counts no stagnation with them).
NB_API nb_status nb_novelty_blend(const double *fitness, const double *novelty, int n, double weight, double base,
                                  double *out, char *msg, size_t msg_size);

/// The archive as JSON: {"dims": d, "capacity": c, "archive": [[...], ...]} (oldest first; numbers
/// that read back to the same bits). Caller frees *json with nb_free.
NB_API nb_status nb_novelty_to_json(const nb_novelty *a, char **json, char *msg, size_t msg_size);
/// The archive of nb_novelty_to_json's text; a bad member named with its value. Caller owns *out.
NB_API nb_status nb_novelty_from_json(const char *json, nb_novelty **out, char *msg, size_t msg_size);

#ifdef __cplusplus
}
#endif
#endif
