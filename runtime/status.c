/* Status messages and the version query. Written in C on purpose: a caller may pass any int
   as an iq_status, which C allows and C++ (enum range rules, UBSan) does not. */
#include "isoquad.h"

IQ_API const char* iq_status_message(iq_status status) {
  switch ((int)status) {
    case IQ_OK: return "ok";
    case IQ_ERR_NULL: return "a required pointer argument is NULL";
    case IQ_ERR_SIZE: return "a buffer or count argument has the wrong size";
    case IQ_ERR_ARGUMENT: return "invalid argument";
    case IQ_ERR_PARAM_NAN: return "a parameter value is NaN or infinite";
    case IQ_ERR_OUT_OF_RANGE: return "a parameter value is outside its range";
    case IQ_ERR_IO: return "file cannot be opened, read or written";
    case IQ_ERR_FORMAT: return "not a valid isoquad ROM (identifier or FlatBuffers verification)";
    case IQ_ERR_VERSION: return "unsupported ROM format version";
    case IQ_ERR_INVALID: return "the ROM breaks an invariant of the format";
    case IQ_ERR_NO_MEMORY: return "out of memory";
    case IQ_ERR_NO_VARIANCE: return "the model has no kriging variance data";
    case IQ_ERR_NONFINITE:
      return "the result is not finite (a parameter far outside its range?): nothing written";
    case IQ_ERR_CHECKSUM: return "integrity trailer missing or checksum mismatch: corrupt ROM";
    default: return "unknown status";
  }
}

IQ_API unsigned iq_version(void) { return IQ_VERSION; }
