// libFuzzer target over the ROM loader: any byte string must open cleanly or fail with an
// error (with and without the checksum); an opened model is exercised through every read path (eval, normals, uncertainty,
// exports) so a check the loader forgot shows up as an ASan/UBSan report.
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "isoquad.h"

namespace {
int null_sink(void*, const void*, size_t) { return 1; }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  iq_model* m = nullptr;
  iq_error err;
  // A mutated file fails its checksum, so the default open exercises only that path; the
  // second open skips the CRC (as a caller who verified the bytes would) to reach the
  // Verifier and the semantic checks behind it.
  if (iq_open_memory(data, size, nullptr, &m, &err) == IQ_OK) iq_close(m);
  iq_open_options skip;
  memset(&skip, 0, sizeof skip);
  skip.skip_checksum = 1;
  m = nullptr;
  if (iq_open_memory(data, size, &skip, &m, &err) != IQ_OK) return 0;
  const size_t D = iq_parameter_count(m), N = iq_vertex_count(m);
  double params[IQ_MAX_PARAMETERS];
  iq_default_parameters(m, params, D);
  float* pos = (float*)malloc(3 * N * sizeof(float));
  float* nrm = (float*)malloc(3 * N * sizeof(float));
  if (pos && nrm) {
    iq_eval(m, params, D, nullptr, pos, 3 * N, nrm, 3 * N, nullptr);
    params[0] += 1e3;  // outside the box: extrapolation path
    iq_eval_options ex = {IQ_RANGE_EXTRAPOLATE};
    iq_eval(m, params, D, &ex, pos, 3 * N, nullptr, 0, nullptr);
    iq_explain_eval(m, params, D, &ex, &err);
    params[0] = 1e300;  // far enough that a linear trend overflows: the non-finite path
    iq_explain_eval(m, params, D, &ex, &err);
    iq_eval(m, params, D, &ex, pos, 3 * N, nrm, 3 * N, nullptr);
    iq_default_parameters(m, params, D);
  }
  iq_uncertainty u;
  iq_eval_uncertainty(m, params, D, nullptr, &u, nullptr);
  iq_eval_vertex_uncertainty(m, params, D, nullptr, pos, N, nullptr);  // pos holds 3N floats
  // Exports are costly on big inputs; fuzzed files are small, keep them bounded anyway.
  if (N <= 4096 && iq_mode_count(m) <= 16) {
    iq_export_options o;
    memset(&o, 0, sizeof o);
    o.animate = 1;
    o.keyframes = 3;
    iq_write_glb(m, params, D, &o, null_sink, nullptr);
    iq_write_morph_glb(m, params, D, &o, null_sink, nullptr);
    iq_write_obj(m, params, D, &o, null_sink, nullptr);
  }
  free(pos);
  free(nrm);
  iq_close(m);
  return 0;
}
