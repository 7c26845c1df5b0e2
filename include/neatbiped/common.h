/// @file common.h
/// Status codes, visibility and small shared helpers of libneatbiped.
#ifndef NEATBIPED_COMMON_H
#define NEATBIPED_COMMON_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32)
#  define NB_API
#elif defined(__GNUC__)
#  define NB_API __attribute__((visibility("default")))
#else
#  define NB_API
#endif

/// Library version (semantic). The JSON schema versions are separate (see io.h).
#define NB_VERSION_MAJOR 0
#define NB_VERSION_MINOR 1
#define NB_VERSION_PATCH 0

/// Return code of every fallible call. NB_OK is 0; everything else is an error.
typedef enum nb_status {
    NB_OK = 0,
    NB_ERR_INVALID_ARG,   ///< a NULL handle, a value out of range, NaN where a number is needed
    NB_ERR_NOMEM,         ///< an allocation failed; the object is unchanged
    NB_ERR_IO,            ///< a file could not be opened, read, written or renamed
    NB_ERR_PARSE,         ///< malformed or truncated input (JSON, an edge list)
    NB_ERR_SCHEMA,        ///< well-formed JSON with a missing, mistyped or out-of-range field
    NB_ERR_VERSION,       ///< a schema version this library does not read
    NB_ERR_NOT_FOUND,     ///< an unknown name (morphology, field, ...)
    NB_ERR_STATE,         ///< the call is not allowed in the object's current state
    NB_ERR_UNSTABLE,      ///< the physics diverged (NaN, runaway velocity, joint separation)
    NB_ERR_BUFFER,        ///< a caller-supplied buffer is too small
    NB_ERR_INTERNAL       ///< a bug or an unexpected exception in a backend; message says more
} nb_status;

/// Static, never-NULL English name of a status ("NB_ERR_PARSE: malformed input").
NB_API const char *nb_status_str(nb_status s);
/// Short static name of a status ("ok", "invalid_arg", "nomem", "io", "parse", "schema", "version",
/// "not_found", "state", "unstable", "buffer", "internal"); NULL for another value.
NB_API const char *nb_status_name(nb_status s);
/// The status of a nb_status_name name; NB_ERR_NOT_FOUND (message listing the names) otherwise.
NB_API nb_status nb_status_from_name(const char *name, nb_status *out, char *msg, size_t msg_size);

/// Library version string, e.g. "0.1.0". Static storage.
NB_API const char *nb_version(void);
/// The source the library was built from: `git describe --always --dirty` of its tree at build
/// time (e.g. "3ccb4d8a1b2c", "...-dirty" with uncommitted changes), or "unknown" outside git.
/// Static storage. evolve records it in every champion's provenance.
NB_API const char *nb_build_id(void);

#ifdef __cplusplus
}
#endif
#endif
