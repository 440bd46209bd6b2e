#include "rom/rom_file.h"

#include <cerrno>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "isoquad.h"
#include "isoquad_rom_generated.h"
#include "util/atomic_file.h"

namespace isoquad::rom {
namespace fbs = isoquad::fb;
namespace {

std::vector<double> flatRowMajor(const Eigen::MatrixXd& m) {
  std::vector<double> v(size_t(m.size()));
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(v.data(), m.rows(), m.cols()) = m;
  return v;
}

std::vector<double> toStd(const Eigen::VectorXd& x) { return std::vector<double>(x.data(), x.data() + x.size()); }

fbs::KernelKind kernelKind(Kernel k) {
  switch (k) {
    case Kernel::SquaredExponential: return fbs::KernelKind::SquaredExponential;
    case Kernel::Matern52: return fbs::KernelKind::Matern52;
    case Kernel::ThinPlateSpline: return fbs::KernelKind::ThinPlateSpline;
    case Kernel::Multiquadric: return fbs::KernelKind::Multiquadric;
  }
  return fbs::KernelKind::SquaredExponential;
}

fbs::TrendKind trendKind(Trend t) {
  return t == Trend::None ? fbs::TrendKind::None : t == Trend::Constant ? fbs::TrendKind::Constant : fbs::TrendKind::Linear;
}

// Boundary edges (used by one face) and the per-vertex boundary flag.
void boundary(const QuadMesh& m, std::vector<uint8_t>& flags, std::vector<uint32_t>& edges) {
  std::unordered_map<uint64_t, int> count;
  auto add = [&](uint32_t a, uint32_t b) {
    count[a < b ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a)]++;
  };
  for (const auto& q : m.quads)
    for (int i = 0; i < 4; ++i) add(q[size_t(i)], q[size_t((i + 1) % 4)]);
  for (const auto& t : m.triangles)
    for (int i = 0; i < 3; ++i) add(t[size_t(i)], t[size_t((i + 1) % 3)]);
  flags.assign(m.positions.size(), 0);
  std::vector<uint64_t> keys;
  for (const auto& [key, c] : count)
    if (c == 1) keys.push_back(key);
  std::sort(keys.begin(), keys.end());  // deterministic file contents
  for (uint64_t key : keys) {
    const uint32_t a = uint32_t(key >> 32), b = uint32_t(key & 0xffffffffu);
    edges.push_back(a), edges.push_back(b);
    if (a < flags.size()) flags[a] |= 1;
    if (b < flags.size()) flags[b] |= 1;
  }
}

template <typename T>
Eigen::VectorXd vec(const flatbuffers::Vector<T>* v) {
  Eigen::VectorXd x(v ? Eigen::Index(v->size()) : 0);
  for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = double(v->Get(flatbuffers::uoffset_t(i)));
  return x;
}

Eigen::MatrixXd mat(const flatbuffers::Vector<double>* v, Eigen::Index rows, Eigen::Index cols, const std::string& what,
                    const std::string& path) {
  if (!v || rows * cols == 0) return Eigen::MatrixXd(rows, v ? cols : 0);
  if (Eigen::Index(v->size()) != rows * cols)
    throw std::runtime_error(path + ": " + what + " has " + std::to_string(v->size()) + " values, expected " +
                             std::to_string(rows * cols));
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(v->data(), rows, cols);
}

// Two kriging modes with the same variance data (R's inverse and what derives from it).
bool sharesVarianceData(const Interpolant& a, const Interpolant& b) {
  return a.kind == InterpolationKind::Kriging && b.kind == InterpolationKind::Kriging &&
         a.r_inverse.size() == b.r_inverse.size() && a.r_inverse == b.r_inverse &&
         a.r_inverse_h.size() == b.r_inverse_h.size() && a.r_inverse_h == b.r_inverse_h &&
         a.g.size() == b.g.size() && a.g == b.g;
}

}  // namespace

void writeRomFile(const Rom& rom, const std::string& path, const RomFileOptions& options) {
  flatbuffers::FlatBufferBuilder b(1 << 20);
  std::vector<flatbuffers::Offset<fbs::Parameter>> params;
  for (const ParameterSpec& p : rom.parameters)
    params.push_back(fbs::CreateParameterDirect(b, p.name.c_str(), p.unit.c_str(), p.min, p.max, p.default_value, p.period));

  std::vector<uint32_t> quads, triangles, sharp;
  for (const auto& q : rom.topology.quads) quads.insert(quads.end(), q.begin(), q.end());
  for (const auto& t : rom.topology.triangles) triangles.insert(triangles.end(), t.begin(), t.end());
  std::vector<uint8_t> flags;
  QuadMesh sized = rom.topology;
  sized.positions.resize(rom.vertexCount());
  boundary(sized, flags, sharp);
  auto connectivity = fbs::CreateConnectivityDirect(b, &quads, &triangles, &rom.topology.quad_patch, &flags, &sharp);

  const Eigen::Index n = rom.training.points.rows();
  // Kriging modes with the last mode's variance data (the shared fit's modes, all but the
  // refitted leading ones) store it once, in Interpolation.shared_*.
  const Interpolant* shared = nullptr;
  if (rom.kind == InterpolationKind::Kriging && rom.interpolants.size() > 1) {
    const Interpolant& last = rom.interpolants.back();
    int same = 0;
    for (const Interpolant& m : rom.interpolants) same += sharesVarianceData(m, last);
    if (same > 1 && last.r_inverse.size()) shared = &last;
  }
  std::vector<flatbuffers::Offset<fbs::Interpolant>> modes;
  for (const Interpolant& m : rom.interpolants) {
    auto ls = toStd(m.length_scales), beta = toStd(m.beta), alpha = toStd(m.alpha);
    const bool own = !shared || !sharesVarianceData(m, *shared);
    std::vector<double> rinv, rinvh, g;
    if (own) rinv = flatRowMajor(m.r_inverse), rinvh = flatRowMajor(m.r_inverse_h), g = flatRowMajor(m.g);
    const bool kriging = m.kind == InterpolationKind::Kriging;
    modes.push_back(fbs::CreateInterpolantDirect(b, kernelKind(m.kernel), trendKind(m.trend), &ls, &beta, &alpha,
                                                 kriging ? m.sigma2 : 0, kriging ? m.nugget : 0, &rinv, &rinvh, &g,
                                                 m.loo_rms));
  }
  auto points = flatRowMajor(rom.training.points), coeffs = flatRowMajor(rom.coefficients);
  std::vector<double> shared_rinv, shared_rinvh, shared_g;
  if (shared)
    shared_rinv = flatRowMajor(shared->r_inverse), shared_rinvh = flatRowMajor(shared->r_inverse_h),
    shared_g = flatRowMajor(shared->g);
  auto interpolation = fbs::CreateInterpolationDirect(
      b, rom.kind == InterpolationKind::Kriging ? fbs::InterpolationKind::Kriging : fbs::InterpolationKind::Rbf,
      &points, &coeffs, &modes, shared ? &shared_rinv : nullptr, shared ? &shared_rinvh : nullptr,
      shared ? &shared_g : nullptr);

  auto proj = toStd(rom.errors.projection_rms);
  auto errors = fbs::CreateErrorEstimatesDirect(b, rom.errors.loo_rms_length, rom.errors.loo_max_length,
                                                rom.errors.bbox_diagonal, &proj, rom.errors.truncation_rms,
                                                rom.errors.captured_energy);
  std::vector<flatbuffers::Offset<fbs::InputHash>> inputs;
  for (const auto& [p, h] : rom.provenance.inputs) inputs.push_back(fbs::CreateInputHashDirect(b, p.c_str(), h.c_str()));
  const Provenance& pv = rom.provenance;
  auto provenance = fbs::CreateProvenanceDirect(b, pv.builder_version.c_str(), pv.created_utc.c_str(),
                                                pv.command_line.c_str(), pv.family.c_str(), &inputs);

  std::vector<float> mean(rom.mean.data(), rom.mean.data() + rom.mean.size());
  // Column-major 3N x K is mode-major, the file's order.
  std::vector<float> mode_values;
  flatbuffers::Offset<fbs::QuantizedModes> quantized = 0;
  if (options.quantize_modes) {
    std::vector<float> scale(size_t(rom.modeCount()));
    std::vector<int16_t> q(size_t(rom.modes.size()));
    for (Eigen::Index k = 0; k < rom.modes.cols(); ++k) {
      const double peak = rom.modes.col(k).cwiseAbs().maxCoeff();
      scale[size_t(k)] = peak > 0 ? float(peak / 32767.0) : 1.0f;
      for (Eigen::Index i = 0; i < rom.modes.rows(); ++i)
        q[size_t(k * rom.modes.rows() + i)] = int16_t(std::lround(rom.modes(i, k) / double(scale[size_t(k)])));
    }
    quantized = fbs::CreateQuantizedModesDirect(b, &scale, &q);
  } else {
    mode_values.assign(rom.modes.data(), rom.modes.data() + rom.modes.size());
  }
  auto sv = toStd(rom.singular_values);
  auto model = fbs::CreateModelDirect(b, 1, 1 /* minor 1: integrity trailer */, &params, uint32_t(rom.vertexCount()), connectivity, &mean,
                                      uint32_t(rom.modeCount()), options.quantize_modes ? nullptr : &mode_values,
                                      quantized, &sv, uint32_t(n), interpolation, errors, provenance,
                                      rom.length_unit.c_str());
  fbs::FinishModelBuffer(b, model);

  unsigned char trailer[IQ_TRAILER_SIZE];  // CRC-32C of every byte (formats/README.md)
  iq_make_trailer(b.GetBufferPointer(), b.GetSize(), trailer);
  // Through a temporary and a rename: a host that has the old file mapped keeps reading it.
  AtomicFile out(path);
  FILE* f = std::fopen(out.temp().c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  const bool ok = std::fwrite(b.GetBufferPointer(), 1, b.GetSize(), f) == b.GetSize() &&
                  std::fwrite(trailer, 1, sizeof trailer, f) == sizeof trailer;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) throw std::runtime_error(path + ": write failed");
  out.commit();
}

Rom readRomFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string buf = ss.str();
  iq_error err;
  if (iq_check_trailer(buf.data(), buf.size(), &err) != IQ_OK) throw std::runtime_error(path + ": " + err.message);
  buf.resize(buf.size() - IQ_TRAILER_SIZE);
  flatbuffers::Verifier verifier(reinterpret_cast<const uint8_t*>(buf.data()), buf.size());
  if (!fbs::ModelBufferHasIdentifier(buf.data()) || !fbs::VerifyModelBuffer(verifier))
    throw std::runtime_error(path + ": not a valid isoquad ROM file");
  const fbs::Model* m = fbs::GetModel(buf.data());
  Rom rom;
  for (const auto* p : *m->parameters()) {
    ParameterSpec s;
    s.name = p->name()->str();
    s.unit = p->unit() ? p->unit()->str() : "";
    s.min = p->min(), s.max = p->max(), s.default_value = p->default_value(), s.period = p->period();
    rom.parameters.push_back(s);
  }
  const Eigen::Index N = m->vertex_count(), K = m->mode_count(), D = Eigen::Index(rom.parameters.size());
  const auto* qm = m->quantized_modes();
  const bool quantized = !m->modes() && qm && qm->scale() && qm->values() &&
                         Eigen::Index(qm->scale()->size()) == K && Eigen::Index(qm->values()->size()) == 3 * N * K;
  if (!m->mean() || Eigen::Index(m->mean()->size()) != 3 * N ||
      (!quantized && (!m->modes() || Eigen::Index(m->modes()->size()) != 3 * N * K)))
    throw std::runtime_error(path + ": mean or modes missing or of the wrong size");
  rom.mean = vec(m->mean());
  if (quantized) {
    rom.modes = Eigen::Map<const Eigen::Matrix<int16_t, Eigen::Dynamic, Eigen::Dynamic>>(qm->values()->data(), 3 * N, K)
                    .cast<double>();
    for (Eigen::Index k = 0; k < K; ++k) rom.modes.col(k) *= double(qm->scale()->Get(flatbuffers::uoffset_t(k)));
  } else {
    rom.modes = Eigen::Map<const Eigen::MatrixXf>(m->modes()->data(), 3 * N, K).cast<double>();
  }
  rom.singular_values = vec(m->singular_values());
  const auto* c = m->connectivity();
  if (c->quads())
    for (flatbuffers::uoffset_t i = 0; i + 3 < c->quads()->size(); i += 4)
      rom.topology.quads.push_back({c->quads()->Get(i), c->quads()->Get(i + 1), c->quads()->Get(i + 2), c->quads()->Get(i + 3)});
  if (c->triangles())
    for (flatbuffers::uoffset_t i = 0; i + 2 < c->triangles()->size(); i += 3)
      rom.topology.triangles.push_back({c->triangles()->Get(i), c->triangles()->Get(i + 1), c->triangles()->Get(i + 2)});
  if (c->quad_patch()) rom.topology.quad_patch.assign(c->quad_patch()->begin(), c->quad_patch()->end());
  rom.topology.positions.resize(size_t(N));
  const auto* ip = m->interpolation();
  rom.kind = ip->kind() == fbs::InterpolationKind::Kriging ? InterpolationKind::Kriging : InterpolationKind::Rbf;
  const Eigen::Index n = m->snapshot_count();
  rom.training.points = mat(ip->training_points(), n, D, "training_points", path);
  rom.coefficients = mat(ip->training_coefficients(), n, K, "training_coefficients", path);
  rom.training.periods.resize(D);
  for (Eigen::Index d = 0; d < D; ++d) {
    const auto& p = rom.parameters[size_t(d)];
    rom.training.periods(d) = p.period / (p.max - p.min);
  }
  if (!ip->modes() || Eigen::Index(ip->modes()->size()) != K)
    throw std::runtime_error(path + ": interpolation has not one model per mode");
  for (const auto* f : *ip->modes()) {
    Interpolant t;
    t.kind = rom.kind;
    if (int(f->kernel()) > int(fbs::KernelKind::Multiquadric))
      throw std::runtime_error(path + ": kernel " + std::to_string(int(f->kernel())) + " is not one the builder makes");
    t.kernel = Kernel(int(f->kernel()));
    t.trend = Trend(int(f->trend()));
    t.length_scales = vec(f->length_scales());
    t.beta = vec(f->beta());
    t.alpha = vec(f->alpha());
    t.sigma2 = f->sigma2(), t.nugget = f->nugget(), t.loo_rms = f->loo_rms();
    const Eigen::Index p = t.beta.size();
    if (t.length_scales.size() != D || t.alpha.size() != n || p != trendSize(t.trend, int(D)))
      throw std::runtime_error(path + ": an interpolant has inconsistent sizes");
    if (rom.kind == InterpolationKind::Kriging) {
      // No variance data of its own: the shared one (format_minor 1), if any.
      auto size = [](const flatbuffers::Vector<double>* v) { return v ? size_t(v->size()) : size_t(0); };
      const bool own = size(f->r_inverse()) + size(f->r_inverse_h()) + size(f->g()) > 0;
      t.r_inverse = mat(own ? f->r_inverse() : ip->shared_r_inverse(), n, n, "r_inverse", path);
      t.r_inverse_h = mat(own ? f->r_inverse_h() : ip->shared_r_inverse_h(), n, p, "r_inverse_h", path);
      t.g = mat(own ? f->g() : ip->shared_g(), p, p, "g", path);
    }
    rom.interpolants.push_back(std::move(t));
  }
  if (const auto* e = m->errors()) {
    rom.errors.loo_rms_length = e->loo_rms_length(), rom.errors.loo_max_length = e->loo_max_length();
    rom.errors.bbox_diagonal = e->bbox_diagonal(), rom.errors.truncation_rms = e->truncation_rms();
    rom.errors.captured_energy = e->captured_energy();
    rom.errors.projection_rms = vec(e->projection_rms());
  }
  if (const auto* pv = m->provenance()) {
    auto str = [](const flatbuffers::String* s) { return s ? s->str() : std::string(); };
    rom.provenance = {str(pv->builder_version()), str(pv->created_utc()), str(pv->command_line()), str(pv->family()), {}};
    if (pv->inputs())
      for (const auto* h : *pv->inputs()) rom.provenance.inputs.push_back({str(h->path()), str(h->sha256())});
  }
  rom.length_unit = m->length_unit() ? m->length_unit()->str() : "";
  return rom;
}

}  // namespace isoquad::rom
