/// @file io.h
/// JSON serialisation (system cJSON) of genomes, NEAT configs and population checkpoints.
/// Every document carries "schema": "<kind>" and "version": N. Files are written atomically
/// (a temporary file in the same folder, fsync, then rename): a failed save leaves the old file.
/// Errors name the file, the field and the value.
#ifndef NEATBIPED_IO_H
#define NEATBIPED_IO_H

#include "neatbiped/common.h"
#include "neatbiped/neat.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NB_GENOME_SCHEMA_VERSION 1
#define NB_CONFIG_SCHEMA_VERSION 1
#define NB_CHECKPOINT_SCHEMA_VERSION 1

/// Genome to a JSON string (caller frees with nb_free).
NB_API nb_status nb_genome_to_json(const nb_genome *g, char **json, char *msg, size_t msg_size);
NB_API nb_status nb_genome_from_json(const char *json, nb_genome **out, char *msg, size_t msg_size);
NB_API nb_status nb_genome_save(const nb_genome *g, const char *path, char *msg, size_t msg_size);
/// Reads a genome file. Also accepts a champion file whose "genome" member holds the genome.
NB_API nb_status nb_genome_load(const char *path, nb_genome **out, char *msg, size_t msg_size);

/// NEAT config from JSON text: either a bare object of fields or a document with a "neat"
/// member (other members are ignored). Fields not given keep cfg's current values; unknown
/// fields and out-of-range values are errors.
NB_API nb_status nb_neat_config_from_json(const char *json, nb_neat_config *cfg, char *msg, size_t msg_size);
NB_API nb_status nb_neat_config_to_json(const nb_neat_config *cfg, char **json, char *msg, size_t msg_size);
NB_API nb_status nb_neat_config_load(const char *path, nb_neat_config *cfg, char *msg, size_t msg_size);

/// Whole population (config, RNG state, markers, genomes, species, fitnesses, history): resuming
/// continues bit-identically to the uninterrupted run, and saving does not perturb the run.
NB_API nb_status nb_pop_save(const nb_pop *p, const char *path, char *msg, size_t msg_size);
NB_API nb_status nb_pop_load(const char *path, nb_pop **out, char *msg, size_t msg_size);
NB_API nb_status nb_pop_to_json(const nb_pop *p, char **json, char *msg, size_t msg_size);
NB_API nb_status nb_pop_from_json(const char *json, nb_pop **out, char *msg, size_t msg_size);

/// Reads a whole file into a NUL-terminated buffer (caller frees with nb_free).
NB_API nb_status nb_file_read(const char *path, char **text, size_t *len, char *msg, size_t msg_size);
/// Writes text atomically (tmp + fsync + rename).
NB_API nb_status nb_file_write_atomic(const char *path, const char *text, size_t len, char *msg, size_t msg_size);
/// Frees memory returned by the library (JSON strings, file contents).
NB_API void nb_free(void *p);

#ifdef __cplusplus
}
#endif
#endif
