#include "rom_parts.h"

#include "isoquad.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace isoquad::test {

namespace {

// Float/short vectors the runtime reads in place get 16-byte alignment (see formats/README.md).
template <typename T>
flatbuffers::Offset<flatbuffers::Vector<T>> aligned(flatbuffers::FlatBufferBuilder& b,
                                                    const std::vector<T>& v) {
  b.ForceVectorAlignment(v.size(), sizeof(T), 16);
  return b.CreateVector(v);
}

}  // namespace

std::vector<uint8_t> serializeRom(const RomParts& p) {
  flatbuffers::FlatBufferBuilder b(1 << 16);
  std::vector<flatbuffers::Offset<fb::Parameter>> params;
  for (const auto& d : p.params)
    params.push_back(fb::CreateParameterDirect(b, d.name.c_str(), d.unit.c_str(), d.min, d.max,
                                               d.default_value, d.period));
  auto params_v = b.CreateVector(params);
  auto quads = aligned(b, p.quads);
  auto conn = fb::CreateConnectivity(b, quads, b.CreateVector(p.triangles),
                                     b.CreateVector(p.quad_patch), b.CreateVector(p.vertex_flags),
                                     b.CreateVector(p.sharp_edges));
  auto mean = aligned(b, p.mean);
  flatbuffers::Offset<flatbuffers::Vector<float>> modes = 0;
  flatbuffers::Offset<fb::QuantizedModes> qmodes = 0;
  if (p.quantize) {
    const size_t n3 = p.mode_count ? p.modes.size() / p.mode_count : 0;
    std::vector<float> scale(p.mode_count);
    std::vector<int16_t> q(p.modes.size());
    for (size_t k = 0; k < p.mode_count; ++k) {
      float mx = 0;
      for (size_t i = 0; i < n3; ++i) mx = std::max(mx, std::fabs(p.modes[k * n3 + i]));
      scale[k] = mx > 0 ? mx / 32767.0f : 1.0f;
      for (size_t i = 0; i < n3; ++i)
        q[k * n3 + i] = (int16_t)std::lround(p.modes[k * n3 + i] / scale[k]);
    }
    auto values = aligned(b, q);
    qmodes = fb::CreateQuantizedModes(b, b.CreateVector(scale), values);
  } else {
    modes = aligned(b, p.modes);
  }
  std::vector<flatbuffers::Offset<fb::Interpolant>> interp;
  for (const auto& in : p.interp)
    interp.push_back(fb::CreateInterpolantDirect(b, in.kernel, in.trend, &in.length_scales,
                                                 &in.beta, &in.alpha, in.sigma2, in.nugget,
                                                 &in.r_inverse, &in.r_inverse_h, &in.g, in.loo_rms));
  auto interpolation = fb::CreateInterpolationDirect(b, p.kind, &p.training_points,
                                                     &p.training_coefficients, &interp);
  auto errors = fb::CreateErrorEstimatesDirect(b, p.loo_rms_length, p.loo_max_length,
                                               p.bbox_diagonal, &p.projection_rms,
                                               p.truncation_rms, p.captured_energy);
  std::vector<flatbuffers::Offset<fb::InputHash>> inputs;
  inputs.push_back(fb::CreateInputHashDirect(b, "generated-in-test", "0"));
  auto prov = fb::CreateProvenanceDirect(b, "tests/runtime rom writer", "2026-01-01T00:00:00Z",
                                         "test", p.family.c_str(), &inputs);
  auto sv = b.CreateVector(p.singular_values);
  auto unit = b.CreateString(p.length_unit);
  fb::ModelBuilder mb(b);
  mb.add_format_major(p.format_major);
  mb.add_format_minor(p.format_minor);
  mb.add_parameters(params_v);
  mb.add_vertex_count(p.vertex_count);
  mb.add_connectivity(conn);
  mb.add_mean(mean);
  mb.add_mode_count(p.mode_count);
  if (!p.quantize) mb.add_modes(modes);
  if (p.quantize) mb.add_quantized_modes(qmodes);
  mb.add_singular_values(sv);
  mb.add_snapshot_count(p.snapshot_count);
  mb.add_interpolation(interpolation);
  mb.add_errors(errors);
  mb.add_provenance(prov);
  mb.add_length_unit(unit);
  b.Finish(mb.Finish(), fb::ModelIdentifier());
  std::vector<uint8_t> bytes(b.GetBufferPointer(), b.GetBufferPointer() + b.GetSize());
  bytes.resize(bytes.size() + IQ_TRAILER_SIZE);
  iq_make_trailer(bytes.data(), b.GetSize(), bytes.data() + b.GetSize());
  return bytes;
}

bool writeFile(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(bytes.data()), (std::streamsize)bytes.size());
  return (bool)f;
}

}  // namespace isoquad::test
