// Test support: open ROM bytes with the C API into an owning handle.
#pragma once
#include <memory>
#include <vector>

#include "isoquad.h"
#include "rom_parts.h"

namespace isoquad::test {

struct ModelCloser {
  void operator()(iq_model* m) const { iq_close(m); }
};
using ModelPtr = std::unique_ptr<iq_model, ModelCloser>;

// Returns the opened model of `bytes` (null on failure; *err holds why).
inline ModelPtr openBytes(const std::vector<uint8_t>& bytes, iq_error* err = nullptr) {
  iq_model* m = nullptr;
  iq_error local;
  iq_open_memory(bytes.data(), bytes.size(), nullptr, &m, err ? err : &local);
  return ModelPtr(m);
}

// Returns the opened model of `parts` serialised.
inline ModelPtr openParts(const RomParts& parts, iq_error* err = nullptr) {
  return openBytes(serializeRom(parts), err);
}

// Returns eval positions at `params` (empty on error).
inline std::vector<float> evalAt(const iq_model* m, const std::vector<double>& params,
                                 iq_range_policy policy = IQ_RANGE_CLAMP) {
  std::vector<float> pos(3 * iq_vertex_count(m));
  iq_eval_options o = {policy};
  if (iq_eval(m, params.data(), params.size(), &o, pos.data(), pos.size(), nullptr, 0, nullptr) != IQ_OK)
    return {};
  return pos;
}

}  // namespace isoquad::test
