// Evaluation: exactness on analytic families, interpolation at training points, quantized
// modes, coefficients, normals, range policies, argument errors, threads, no allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "support/families.h"
#include "support/open_rom.h"

using namespace isoquad::test;

namespace {

double maxDiff(const std::vector<float>& a, const std::vector<double>& b) {
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs((double)a[i] - b[i]));
  return a.size() == b.size() ? m : INFINITY;
}

}  // namespace

TEST(RuntimeEval, CylinderFamilyIsExactAnywhereInTheBox) {
  Tube t;
  auto model = openParts(cylinderRom());
  ASSERT_TRUE(model);
  EXPECT_EQ(iq_mode_count(model.get()), 2u);
  for (auto p : std::vector<std::vector<double>>{{1, 1}, {1.23, 2.71}, {2, 3}, {1.9, 1.1}})
    EXPECT_LT(maxDiff(evalAt(model.get(), p), cylinder(t, p[0], p[1])), 2e-5) << p[0] << "," << p[1];
}

TEST(RuntimeEval, TwistFamilyInterpolatesItsSnapshots) {
  Tube t;
  auto model = openParts(twistRom());
  ASSERT_TRUE(model);
  for (const auto& p : gridPoints(twistParams(), 4))
    EXPECT_LT(maxDiff(evalAt(model.get(), p), twisted(t, p[0], p[1])), 1e-4);
  // Between training points the kriging model is an approximation, but a close one.
  EXPECT_LT(maxDiff(evalAt(model.get(), {1.4, 0.7}), twisted(t, 1.4, 0.7)), 0.05);
}

TEST(RuntimeEval, CoefficientsAtTrainingPointsAreTheSnapshotCoefficients) {
  RomParts parts = twistRom();
  auto model = openParts(parts);
  const size_t K = parts.mode_count;
  auto points = gridPoints(twistParams(), 4);
  for (size_t i = 0; i < points.size(); ++i) {
    std::vector<double> c(K);
    ASSERT_EQ(iq_eval_coefficients(model.get(), points[i].data(), 2, nullptr, c.data(), K, nullptr), IQ_OK);
    for (size_t k = 0; k < K; ++k)
      EXPECT_NEAR(c[k], parts.training_coefficients[i * K + k], 1e-6 * (1 + std::fabs(c[k])));
  }
}

TEST(RuntimeEval, FromCoefficientsIsMeanPlusModes) {
  RomParts parts = cylinderRom();
  auto model = openParts(parts);
  const double c[2] = {0.3, -1.2};
  std::vector<float> pos(parts.mean.size());
  ASSERT_EQ(iq_eval_from_coefficients(model.get(), c, 2, pos.data(), pos.size(), nullptr, 0), IQ_OK);
  for (size_t i = 0; i < pos.size(); ++i)
    EXPECT_NEAR(pos[i], parts.mean[i] + c[0] * parts.modes[i] + c[1] * parts.modes[pos.size() + i], 1e-5);
  EXPECT_EQ(iq_eval_from_coefficients(model.get(), c, 1, pos.data(), pos.size(), nullptr, 0), IQ_ERR_SIZE);
  const double bad[2] = {NAN, 0};
  EXPECT_EQ(iq_eval_from_coefficients(model.get(), bad, 2, pos.data(), pos.size(), nullptr, 0), IQ_ERR_PARAM_NAN);
}

TEST(RuntimeEval, QuantizedModesStayWithinTheirRoundingBound) {
  RomParts parts = twistRom();
  auto exact = openParts(parts);
  parts.quantize = true;
  auto q16 = openParts(parts);
  ASSERT_TRUE(q16);
  EXPECT_TRUE(iq_is_quantized(q16.get()));
  EXPECT_FALSE(iq_is_quantized(exact.get()));
  const std::vector<double> p = {1.37, 0.81};
  std::vector<double> c(parts.mode_count);
  iq_eval_coefficients(exact.get(), p.data(), 2, nullptr, c.data(), c.size(), nullptr);
  // Each mode value is off by at most scale/2 = max|mode|/65534.
  const size_t n3 = parts.mean.size();
  double bound = 1e-5;
  for (size_t k = 0; k < c.size(); ++k) {
    float mx = 0;
    for (size_t i = 0; i < n3; ++i) mx = std::max(mx, std::fabs(parts.modes[k * n3 + i]));
    bound += std::fabs(c[k]) * mx / 65534.0 * 1.01;
  }
  auto a = evalAt(exact.get(), p), b = evalAt(q16.get(), p);
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (double)std::fabs(a[i] - b[i]));
  EXPECT_LT(worst, bound);
  EXPECT_GT(worst, 0.0);  // it really is a different encoding
}

TEST(RuntimeEval, CylinderNormalsPointRadiallyOutward) {
  Tube t;
  auto model = openParts(cylinderRom());
  const double p[2] = {1.5, 2};
  std::vector<float> pos(3 * t.vertexCount()), nrm(pos.size());
  ASSERT_EQ(iq_eval(model.get(), p, 2, nullptr, pos.data(), pos.size(), nrm.data(), nrm.size(), nullptr), IQ_OK);
  for (size_t v = 0; v < t.vertexCount(); ++v) {
    double a = 2 * M_PI * (double)(v % t.around) / (double)t.around;
    EXPECT_NEAR(nrm[3 * v], std::cos(a), 1e-4);
    EXPECT_NEAR(nrm[3 * v + 1], std::sin(a), 1e-4);
    EXPECT_NEAR(nrm[3 * v + 2], 0, 1e-4);
  }
}

TEST(RuntimeEval, RangePoliciesClampExtrapolateOrRefuse) {
  Tube t;
  auto model = openParts(cylinderRom());
  const double outside[2] = {2.5, 2};
  std::vector<float> pos(3 * t.vertexCount());
  unsigned flags = 99;
  iq_eval_options clamp = {IQ_RANGE_CLAMP}, extra = {IQ_RANGE_EXTRAPOLATE}, err = {IQ_RANGE_ERROR};
  ASSERT_EQ(iq_eval(model.get(), outside, 2, &clamp, pos.data(), pos.size(), nullptr, 0, &flags), IQ_OK);
  EXPECT_EQ(flags, IQ_EVAL_CLAMPED);
  EXPECT_LT(maxDiff(pos, cylinder(t, 2, 2)), 2e-5);
  ASSERT_EQ(iq_eval(model.get(), outside, 2, &extra, pos.data(), pos.size(), nullptr, 0, &flags), IQ_OK);
  EXPECT_EQ(flags, IQ_EVAL_EXTRAPOLATED);
  EXPECT_LT(maxDiff(pos, cylinder(t, 2.5, 2)), 2e-5);  // the linear family extrapolates exactly
  EXPECT_EQ(iq_eval(model.get(), outside, 2, &err, pos.data(), pos.size(), nullptr, 0, &flags), IQ_ERR_OUT_OF_RANGE);
  const double inside[2] = {1.5, 2};
  ASSERT_EQ(iq_eval(model.get(), inside, 2, &err, pos.data(), pos.size(), nullptr, 0, &flags), IQ_OK);
  EXPECT_EQ(flags, 0u);
}

TEST(RuntimeEval, BadArgumentsReturnErrorsNeverCrash) {
  Tube t;
  auto model = openParts(cylinderRom());
  iq_model* m = model.get();
  std::vector<float> pos(3 * t.vertexCount());
  const double ok[2] = {1.5, 2}, nan[2] = {NAN, 2}, inf[2] = {1.5, INFINITY};
  EXPECT_EQ(iq_eval(nullptr, ok, 2, nullptr, pos.data(), pos.size(), nullptr, 0, nullptr), IQ_ERR_NULL);
  EXPECT_EQ(iq_eval(m, nullptr, 2, nullptr, pos.data(), pos.size(), nullptr, 0, nullptr), IQ_ERR_NULL);
  EXPECT_EQ(iq_eval(m, ok, 2, nullptr, nullptr, pos.size(), nullptr, 0, nullptr), IQ_ERR_NULL);
  EXPECT_EQ(iq_eval(m, ok, 1, nullptr, pos.data(), pos.size(), nullptr, 0, nullptr), IQ_ERR_SIZE);
  EXPECT_EQ(iq_eval(m, ok, 2, nullptr, pos.data(), pos.size() - 1, nullptr, 0, nullptr), IQ_ERR_SIZE);
  EXPECT_EQ(iq_eval(m, ok, 2, nullptr, pos.data(), pos.size(), pos.data(), 3, nullptr), IQ_ERR_SIZE);
  EXPECT_EQ(iq_eval(m, nan, 2, nullptr, pos.data(), pos.size(), nullptr, 0, nullptr), IQ_ERR_PARAM_NAN);
  EXPECT_EQ(iq_eval(m, inf, 2, nullptr, pos.data(), pos.size(), nullptr, 0, nullptr), IQ_ERR_PARAM_NAN);
  iq_eval_options bad_policy = {(iq_range_policy)7};
  EXPECT_EQ(iq_eval(m, ok, 2, &bad_policy, pos.data(), pos.size(), nullptr, 0, nullptr), IQ_ERR_ARGUMENT);
  iq_parameter_info info;
  EXPECT_EQ(iq_get_parameter(m, 2, &info), IQ_ERR_ARGUMENT);
  EXPECT_EQ(iq_get_parameter(m, 0, nullptr), IQ_ERR_NULL);
  EXPECT_EQ(iq_find_parameter(m, "nope"), -1);
  EXPECT_EQ(iq_find_parameter(m, nullptr), -1);
  EXPECT_EQ(iq_vertex_count(nullptr), 0u);
  std::vector<uint32_t> q(4 * iq_quad_count(m));
  EXPECT_EQ(iq_get_quads(m, q.data(), q.size() - 1), IQ_ERR_SIZE);
  EXPECT_EQ(iq_get_quads(m, q.data(), q.size()), IQ_OK);
  EXPECT_EQ(q, t.quads());
  EXPECT_STRNE(iq_status_message(IQ_ERR_INVALID), iq_status_message(IQ_ERR_FORMAT));
  EXPECT_STREQ(iq_status_message((iq_status)1234), "unknown status");
  EXPECT_EQ(iq_version(), (unsigned)IQ_VERSION);
}

TEST(RuntimeEval, ParameterInfoAndDefaults) {
  auto model = openParts(cylinderRom());
  ASSERT_EQ(iq_parameter_count(model.get()), 2u);
  iq_parameter_info info;
  ASSERT_EQ(iq_get_parameter(model.get(), 1, &info), IQ_OK);
  EXPECT_STREQ(info.name, "height");
  EXPECT_STREQ(info.unit, "mm");
  EXPECT_EQ(info.min, 1);
  EXPECT_EQ(info.max, 3);
  EXPECT_EQ(info.default_value, 2);
  EXPECT_EQ(iq_find_parameter(model.get(), "height"), 1);
  double d[2];
  ASSERT_EQ(iq_default_parameters(model.get(), d, 2), IQ_OK);
  EXPECT_EQ(d[0], 1.5);
  EXPECT_STREQ(iq_length_unit(model.get()), "mm");
}

TEST(RuntimeEval, CyclicParameterWrapsAndIsContinuousAcrossTheSeam) {
  Tube t;
  std::vector<ParamDef> params = {{"radius", "mm", 1, 2, 1.5, 0}, {"angle", "deg", 0, 360, 0, 360}};
  auto shape = [&](const std::vector<double>& v) {
    auto p = cylinder(t, v[0], 2);
    double a = v[1] * M_PI / 180;
    for (size_t i = 0; i < p.size(); i += 3) {
      p[i] += 0.3 * std::cos(a);
      p[i + 1] += 0.3 * std::sin(a);
    }
    return p;
  };
  std::vector<std::vector<double>> points;
  for (double r : {1.0, 1.5, 2.0})
    for (double a = 0; a < 360; a += 45) points.push_back({r, a});
  FitOptions o;
  o.trend = isoquad::fb::TrendKind::Constant;  // a linear trend would jump at the seam
  o.length_scale = 0.3;
  auto model = openParts(fitRom(params, t.quads(), t.vertexCount(), points, shape, o));
  ASSERT_TRUE(model);
  auto a = evalAt(model.get(), {1.5, -90}), b = evalAt(model.get(), {1.5, 270});
  EXPECT_EQ(a, b);
  // Periodic kernel: the two sides of the seam agree (a plain kernel would not).
  auto before = evalAt(model.get(), {1.5, 359.9}), after = evalAt(model.get(), {1.5, 0.1});
  EXPECT_LT(maxDiff(before, std::vector<double>(after.begin(), after.end())), 2e-3);
  EXPECT_LT(maxDiff(before, shape({1.5, 359.9})), 2e-3);
  EXPECT_LT(maxDiff(evalAt(model.get(), {1.5, 135}), shape({1.5, 135})), 1e-4);  // training point
}

TEST(RuntimeEval, RbfModelInterpolatesAndHasNoVariance) {
  Tube t;
  FitOptions o;
  o.kind = isoquad::fb::InterpolationKind::Rbf;
  o.kernel = isoquad::fb::KernelKind::ThinPlateSpline;
  auto model = openParts(twistRom(o));
  ASSERT_TRUE(model);
  EXPECT_FALSE(iq_has_variance(model.get()));
  for (const auto& p : gridPoints(twistParams(), 4))
    EXPECT_LT(maxDiff(evalAt(model.get(), p), twisted(t, p[0], p[1])), 1e-4);
  iq_uncertainty u;
  const double p[2] = {1.5, 0.5};
  EXPECT_EQ(iq_eval_uncertainty(model.get(), p, 2, nullptr, &u, nullptr), IQ_ERR_NO_VARIANCE);
}

TEST(RuntimeEval, ConcurrentEvaluationsOfOneModelAgreeWithSerialOnes) {
  auto model = openParts(twistRom());
  std::vector<std::vector<double>> points;
  for (int i = 0; i < 32; ++i) points.push_back({1 + i / 31.0, 1.5 * ((i * 7) % 32) / 31.0});
  std::vector<std::vector<float>> serial, parallel(points.size());
  for (const auto& p : points) serial.push_back(evalAt(model.get(), p));
  std::vector<std::thread> threads;
  for (int th = 0; th < 4; ++th)
    threads.emplace_back([&, th] {
      for (size_t i = (size_t)th; i < points.size(); i += 4) parallel[i] = evalAt(model.get(), points[i]);
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(serial, parallel);
}

namespace {
struct Counting {
  size_t allocs = 0, frees = 0;
};
void* countingAlloc(void* user, size_t size) {
  ++static_cast<Counting*>(user)->allocs;
  return malloc(size);
}
void countingFree(void* user, void* p) {
  ++static_cast<Counting*>(user)->frees;
  free(p);
}
}  // namespace

TEST(RuntimeEval, EvalAllocatesNothingAndTheAllocatorIsUsedForTheModel) {
  auto bytes = serializeRom(twistRom());
  Counting count;
  iq_allocator a = {countingAlloc, countingFree, &count};
  iq_open_options o = {};
  o.allocator = &a;
  iq_model* m = nullptr;
  ASSERT_EQ(iq_open_memory(bytes.data(), bytes.size(), &o, &m, nullptr), IQ_OK);
  const size_t after_open = count.allocs;
  EXPECT_GE(after_open, 2u);
  std::vector<float> pos(3 * iq_vertex_count(m)), nrm(pos.size());
  const double p[2] = {1.2, 0.3};
  iq_uncertainty u;
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(iq_eval(m, p, 2, nullptr, pos.data(), pos.size(), nrm.data(), nrm.size(), nullptr), IQ_OK);
    ASSERT_EQ(iq_eval_uncertainty(m, p, 2, nullptr, &u, nullptr), IQ_OK);
  }
  // The finiteness check and its explanation allocate nothing either.
  const double far[2] = {1e40, 0.3};
  iq_eval_options extra = {IQ_RANGE_EXTRAPOLATE};
  iq_error err;
  ASSERT_EQ(iq_eval(m, far, 2, &extra, pos.data(), pos.size(), nrm.data(), nrm.size(), nullptr), IQ_ERR_NONFINITE);
  ASSERT_EQ(iq_explain_eval(m, far, 2, &extra, &err), IQ_ERR_NONFINITE);
  EXPECT_EQ(count.allocs, after_open);
  iq_close(m);
  EXPECT_EQ(count.frees, count.allocs);
}
