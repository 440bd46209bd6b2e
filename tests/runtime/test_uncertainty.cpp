// Uncertainty: kriging variance mapped to a length, zero at training points, growing away.
#include <gtest/gtest.h>

#include <cmath>

#include "support/families.h"
#include "support/open_rom.h"

using namespace isoquad::test;

TEST(RuntimeUncertainty, VanishesAtTrainingPointsAndGrowsBetweenThem) {
  auto model = openParts(twistRom());
  ASSERT_TRUE(iq_has_variance(model.get()));
  iq_uncertainty at, mid;
  const double train[2] = {1.0 + 1.0 / 3.0, 0.5}, between[2] = {1.5, 0.75};
  ASSERT_EQ(iq_eval_uncertainty(model.get(), train, 2, nullptr, &at, nullptr), IQ_OK);
  ASSERT_EQ(iq_eval_uncertainty(model.get(), between, 2, nullptr, &mid, nullptr), IQ_OK);
  EXPECT_LT(at.kriging_rms, 1e-5);
  EXPECT_GT(mid.kriging_rms, 10 * at.kriging_rms + 1e-7);
  EXPECT_GE(mid.total_rms, mid.truncation_rms);
  EXPECT_NEAR(mid.total_rms * mid.total_rms,
              mid.kriging_rms * mid.kriging_rms + mid.truncation_rms * mid.truncation_rms, 1e-12);
}

TEST(RuntimeUncertainty, MatchesTheKrigingFormulaComputedInTheTest) {
  // One mode, one parameter: s2 computed by hand from the stored matrices.
  RomParts parts = twistRom();
  auto model = openParts(parts);
  const double p[2] = {1.7, 1.1};
  const size_t n = parts.snapshot_count, K = parts.mode_count, P = 3;
  const double x[2] = {(1.7 - 1) / 1.0, 1.1 / 1.5};
  double sum = 0;
  for (size_t k = 0; k < K; ++k) {
    const auto& in = parts.interp[k];
    std::vector<double> r(n);
    for (size_t i = 0; i < n; ++i) {
      double d2 = 0;
      for (int d = 0; d < 2; ++d) d2 += std::pow((x[d] - parts.training_points[2 * i + d]) / in.length_scales[d], 2);
      r[i] = kernelValue(in.kernel, d2);
    }
    double rr = 0;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) rr += r[i] * in.r_inverse[i * n + j] * r[j];
    double h[3] = {1, x[0], x[1]}, u[3];
    for (size_t a = 0; a < P; ++a) {
      u[a] = -h[a];
      for (size_t i = 0; i < n; ++i) u[a] += in.r_inverse_h[i * P + a] * r[i];
    }
    double ugu = 0;
    for (size_t a = 0; a < P; ++a)
      for (size_t b = 0; b < P; ++b) ugu += u[a] * in.g[a * P + b] * u[b];
    sum += std::max(0.0, in.sigma2 * (1 + in.nugget - rr + ugu));
  }
  iq_uncertainty out;
  ASSERT_EQ(iq_eval_uncertainty(model.get(), p, 2, nullptr, &out, nullptr), IQ_OK);
  EXPECT_NEAR(out.kriging_rms, std::sqrt(sum / parts.vertex_count), 1e-9);
  EXPECT_DOUBLE_EQ(out.truncation_rms, parts.truncation_rms);
}

TEST(RuntimeUncertainty, KrigingWithoutStoredMatricesReportsNoVariance) {
  FitOptions o;
  o.variance = false;
  auto model = openParts(twistRom(o));
  ASSERT_TRUE(model);
  EXPECT_FALSE(iq_has_variance(model.get()));
  iq_uncertainty u;
  const double p[2] = {1.5, 0.5};
  EXPECT_EQ(iq_eval_uncertainty(model.get(), p, 2, nullptr, &u, nullptr), IQ_ERR_NO_VARIANCE);
  EXPECT_EQ(iq_eval_uncertainty(model.get(), p, 2, nullptr, nullptr, nullptr), IQ_ERR_NULL);
}

// The per-vertex map: its mean square is kriging_rms^2 (modes are unit vectors), it vanishes
// at a training point, and quantized modes give the same map to their rounding.
TEST(RuntimeUncertainty, VertexMapAveragesToTheKrigingRms) {
  RomParts parts = twistRom();
  auto model = openParts(parts);
  const size_t N = iq_vertex_count(model.get());
  std::vector<float> sd(N);
  const double between[2] = {1.5, 0.75}, train[2] = {1.0 + 1.0 / 3.0, 0.5};
  ASSERT_EQ(iq_eval_vertex_uncertainty(model.get(), between, 2, nullptr, sd.data(), N, nullptr), IQ_OK);
  iq_uncertainty u;
  ASSERT_EQ(iq_eval_uncertainty(model.get(), between, 2, nullptr, &u, nullptr), IQ_OK);
  double sum = 0, peak = 0;
  for (float s : sd) {
    EXPECT_GE(s, 0.0f);
    sum += double(s) * s;
    peak = std::max(peak, double(s));
  }
  EXPECT_NEAR(std::sqrt(sum / N), u.kriging_rms, 1e-6 * u.kriging_rms + 1e-12);
  EXPECT_GT(peak, std::sqrt(sum / N));  // a map, not a constant: the twist moves the top rows most
  ASSERT_EQ(iq_eval_vertex_uncertainty(model.get(), train, 2, nullptr, sd.data(), N, nullptr), IQ_OK);
  for (float s : sd) EXPECT_LT(s, 1e-4);
  RomParts q = parts;
  q.quantize = true;
  auto quantized = openParts(q);
  std::vector<float> sq(N);
  ASSERT_EQ(iq_eval_vertex_uncertainty(quantized.get(), between, 2, nullptr, sq.data(), N, nullptr), IQ_OK);
  ASSERT_EQ(iq_eval_vertex_uncertainty(model.get(), between, 2, nullptr, sd.data(), N, nullptr), IQ_OK);
  for (size_t i = 0; i < N; ++i) EXPECT_NEAR(sq[i], sd[i], 1e-3 * peak);
}

TEST(RuntimeUncertainty, VertexMapErrors) {
  FitOptions o;
  o.variance = false;
  auto without = openParts(twistRom(o));
  auto model = openParts(twistRom());
  const size_t N = iq_vertex_count(model.get());
  std::vector<float> sd(N);
  const double p[2] = {1.5, 0.5}, nan[2] = {NAN, 0.5};
  EXPECT_EQ(iq_eval_vertex_uncertainty(without.get(), p, 2, nullptr, sd.data(), N, nullptr), IQ_ERR_NO_VARIANCE);
  EXPECT_EQ(iq_eval_vertex_uncertainty(model.get(), p, 2, nullptr, sd.data(), N - 1, nullptr), IQ_ERR_SIZE);
  EXPECT_EQ(iq_eval_vertex_uncertainty(model.get(), p, 2, nullptr, nullptr, N, nullptr), IQ_ERR_NULL);
  EXPECT_EQ(iq_eval_vertex_uncertainty(model.get(), nan, 2, nullptr, sd.data(), N, nullptr), IQ_ERR_PARAM_NAN);
  EXPECT_EQ(iq_eval_vertex_uncertainty(model.get(), p, 1, nullptr, sd.data(), N, nullptr), IQ_ERR_SIZE);
}
