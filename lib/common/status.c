#include "neatbiped/common.h"
#include "nb_internal.h"

#include <stdarg.h>
#include <stdio.h>

const char *nb_status_str(nb_status s)
{
    switch (s) {
    case NB_OK: return "NB_OK: success";
    case NB_ERR_INVALID_ARG: return "NB_ERR_INVALID_ARG: invalid argument";
    case NB_ERR_NOMEM: return "NB_ERR_NOMEM: out of memory";
    case NB_ERR_IO: return "NB_ERR_IO: input/output error";
    case NB_ERR_PARSE: return "NB_ERR_PARSE: malformed input";
    case NB_ERR_SCHEMA: return "NB_ERR_SCHEMA: invalid field";
    case NB_ERR_VERSION: return "NB_ERR_VERSION: unsupported schema version";
    case NB_ERR_NOT_FOUND: return "NB_ERR_NOT_FOUND: not found";
    case NB_ERR_STATE: return "NB_ERR_STATE: not allowed in this state";
    case NB_ERR_UNSTABLE: return "NB_ERR_UNSTABLE: simulation diverged";
    case NB_ERR_BUFFER: return "NB_ERR_BUFFER: buffer too small";
    case NB_ERR_INTERNAL: return "NB_ERR_INTERNAL: internal error";
    }
    return "unknown status";
}

const char *nb_version(void)
{
    return "0.1.0";
}

nb_status nb_fail(char *msg, size_t msg_size, nb_status s, const char *fmt, ...)
{
    if (msg && msg_size > 0) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(msg, msg_size, fmt, ap);
        va_end(ap);
    }
    return s;
}
