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

/// Limits of what a document may hold (docs/formats.md, "Limits"). A file larger than
/// NB_MAX_DOCUMENT_BYTES (256 MiB) is refused before it is read: nb_file_read and every *_load;
/// the environment variable NB_MAX_DOCUMENT_BYTES (a whole number of bytes) replaces the default,
/// and nb_file_read_max takes a limit per call.
#define NB_MAX_DOCUMENT_BYTES ((size_t)256 << 20)
/// A genome document (also inside a checkpoint) may have at most this many neurons...
#define NB_MAX_GENOME_NODES 1000000
/// ...and this many connections (NB_MAX_MINIMAL_CONNS: every genome nb_genome_create_minimal makes).
#define NB_MAX_GENOME_CONNS 10000000

/// Genome to a JSON string (caller frees with nb_free).
NB_API nb_status nb_genome_to_json(const nb_genome *g, char **json, char *msg, size_t msg_size);
/// Genome from JSON text (a genome document, or a champion file's "genome" member); caller owns *out
/// (NULL on error). Every double reads back bit for bit; malformed, truncated or inconsistent input
/// (dangling endpoints, duplicate markers) is an error naming the field.
NB_API nb_status nb_genome_from_json(const char *json, nb_genome **out, char *msg, size_t msg_size);
/// Writes nb_genome_to_json's text to path atomically.
NB_API nb_status nb_genome_save(const nb_genome *g, const char *path, char *msg, size_t msg_size);
/// Reads a genome file. Also accepts a champion file whose "genome" member holds the genome.
NB_API nb_status nb_genome_load(const char *path, nb_genome **out, char *msg, size_t msg_size);

/// NEAT config from JSON text: either a document with a "neat" member (other members are ignored),
/// or an object of fields (beside which "schema", "version", "about" and "trial" may stand). Fields
/// not given keep cfg's current values; unknown fields and out-of-range values are errors (cfg is
/// unchanged then).
NB_API nb_status nb_neat_config_from_json(const char *json, nb_neat_config *cfg, char *msg, size_t msg_size);
/// Every field of cfg as a config document (caller frees with nb_free); NB_ERR_INVALID_ARG if a
/// double field is NaN or infinite (JSON cannot hold it). Ranges are not checked here.
NB_API nb_status nb_neat_config_to_json(const nb_neat_config *cfg, char **json, char *msg, size_t msg_size);
/// nb_neat_config_from_json on a file's text; errors name the file.
NB_API nb_status nb_neat_config_load(const char *path, nb_neat_config *cfg, char *msg, size_t msg_size);

/// Whole population (config, RNG state, markers, genomes, species, fitnesses, history): resuming
/// continues bit-identically to the uninterrupted run, and saving does not perturb the run.
/// nb_pop_save writes the checkpoint atomically; nb_pop_load reads one (caller owns *out, NULL on
/// error); nb_pop_to_json / nb_pop_from_json do the same with text (caller frees with nb_free).
NB_API nb_status nb_pop_save(const nb_pop *p, const char *path, char *msg, size_t msg_size);
NB_API nb_status nb_pop_load(const char *path, nb_pop **out, char *msg, size_t msg_size);
NB_API nb_status nb_pop_to_json(const nb_pop *p, char **json, char *msg, size_t msg_size);
NB_API nb_status nb_pop_from_json(const char *json, nb_pop **out, char *msg, size_t msg_size);

/// Reads a whole regular file or pipe (a FIFO, /dev/stdin) once into a NUL-terminated buffer
/// (caller frees with nb_free; *len, if len is not NULL, excludes the NUL). Folders and devices are
/// refused (NB_ERR_IO) without being opened, and so is a document larger than NB_MAX_DOCUMENT_BYTES
/// (or the environment's NB_MAX_DOCUMENT_BYTES): a regular file before it is read.
NB_API nb_status nb_file_read(const char *path, char **text, size_t *len, char *msg, size_t msg_size);
/// nb_file_read with a limit of max bytes (0: the default of nb_file_read).
NB_API nb_status nb_file_read_max(const char *path, size_t max, char **text, size_t *len, char *msg, size_t msg_size);
/// Writes text atomically (tmp + fsync + rename).
NB_API nb_status nb_file_write_atomic(const char *path, const char *text, size_t len, char *msg, size_t msg_size);
/// Frees memory returned by the library (JSON strings, file contents).
NB_API void nb_free(void *p);

#ifdef __cplusplus
}
#endif
#endif
