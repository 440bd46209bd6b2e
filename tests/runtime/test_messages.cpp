// No silent NaN and messages that name the thing: a point whose result is not finite gives
// IQ_ERR_NONFINITE and writes nothing; iq_explain_eval names the parameter, its value and its
// range for range, NaN and non-finite failures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "support/families.h"
#include "support/open_rom.h"

using namespace isoquad::test;

namespace {

std::string explain(const iq_model* m, std::vector<double> p, iq_range_policy policy, iq_status expected) {
  iq_eval_options o = {policy};
  iq_error err;
  EXPECT_EQ(iq_explain_eval(m, p.data(), p.size(), &o, &err), expected) << err.message;
  EXPECT_EQ(err.status, expected);
  return err.message;
}

int countingSink(void* user, const void*, size_t size) {
  *static_cast<size_t*>(user) += size;
  return 1;
}

}  // namespace

TEST(RuntimeMessages, FarExtrapolationIsRefusedNotWrittenAsNaN) {
  for (const RomParts& parts : {cylinderRom(), twistRom()}) {
    auto model = openParts(parts);
    ASSERT_TRUE(model);
    iq_model* m = model.get();
    const double far[2] = {1e40, 1};
    iq_eval_options extra = {IQ_RANGE_EXTRAPOLATE};
    std::vector<float> pos(3 * iq_vertex_count(m), 7.0f), nrm(pos.size(), 7.0f);
    unsigned flags = 0;
    EXPECT_EQ(iq_eval(m, far, 2, &extra, pos.data(), pos.size(), nrm.data(), nrm.size(), &flags),
              IQ_ERR_NONFINITE);
    EXPECT_EQ(pos, std::vector<float>(pos.size(), 7.0f));  // untouched: no half-computed output
    std::vector<double> c(iq_mode_count(m));
    EXPECT_EQ(iq_eval_coefficients(m, far, 2, &extra, c.data(), c.size(), nullptr), IQ_ERR_NONFINITE);
    size_t written = 0;
    iq_export_options eo = {};
    eo.range_policy = IQ_RANGE_EXTRAPOLATE;
    EXPECT_EQ(iq_write_obj(m, far, 2, &eo, countingSink, &written), IQ_ERR_NONFINITE);
    EXPECT_EQ(iq_write_glb(m, far, 2, &eo, countingSink, &written), IQ_ERR_NONFINITE);
    EXPECT_EQ(written, 0u);
    // The same point clamped is fine, and so is a modest extrapolation.
    EXPECT_EQ(iq_eval(m, far, 2, nullptr, pos.data(), pos.size(), nullptr, 0, nullptr), IQ_OK);
    const double near[2] = {2.5, 1};
    EXPECT_EQ(iq_eval(m, near, 2, &extra, pos.data(), pos.size(), nullptr, 0, nullptr), IQ_OK);
    for (float v : pos) ASSERT_TRUE(std::isfinite(v));
    const std::string msg = explain(m, {1e40, 1}, IQ_RANGE_EXTRAPOLATE, IQ_ERR_NONFINITE);
    EXPECT_NE(msg.find("'radius' = 1e+40 mm (range [1, 2] mm) is too far outside"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("height"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("twist"), std::string::npos) << msg;
    explain(m, {2.5, 1}, IQ_RANGE_EXTRAPOLATE, IQ_OK);
  }
}

TEST(RuntimeMessages, HugeCoefficientsAreRefusedBeforeTheGeometry) {
  auto model = openParts(cylinderRom());
  std::vector<double> c(iq_mode_count(model.get()), 1e300);
  std::vector<float> pos(3 * iq_vertex_count(model.get()), 7.0f);
  EXPECT_EQ(iq_eval_from_coefficients(model.get(), c.data(), c.size(), pos.data(), pos.size(), nullptr, 0),
            IQ_ERR_NONFINITE);
  EXPECT_EQ(pos[0], 7.0f);
  c.assign(c.size(), 0);
  EXPECT_EQ(iq_eval_from_coefficients(model.get(), c.data(), c.size(), pos.data(), pos.size(), nullptr, 0), IQ_OK);
}

TEST(RuntimeMessages, RangeErrorsNameTheParameterItsValueAndItsRange) {
  auto model = openParts(cylinderRom());
  iq_model* m = model.get();
  std::string msg = explain(m, {1.5, 3.5}, IQ_RANGE_ERROR, IQ_ERR_OUT_OF_RANGE);
  EXPECT_EQ(msg, "parameter 'height' = 3.5 mm is outside its range [1, 3] mm (range policy: error)");
  // Just past the end prints as itself, not rounded onto the bound.
  msg = explain(m, {1.5, 3.0000001}, IQ_RANGE_ERROR, IQ_ERR_OUT_OF_RANGE);
  EXPECT_EQ(msg, "parameter 'height' = 3.0000001 mm is outside its range [1, 3] mm (range policy: error)");
  msg = explain(m, {NAN, 2}, IQ_RANGE_CLAMP, IQ_ERR_PARAM_NAN);
  EXPECT_NE(msg.find("parameter 'radius' is nan"), std::string::npos) << msg;
  msg = explain(m, {1.5}, IQ_RANGE_CLAMP, IQ_ERR_SIZE);
  EXPECT_EQ(msg, "1 parameter values given, the model has 2");
  msg = explain(m, {1.5, 2}, (iq_range_policy)7, IQ_ERR_ARGUMENT);
  EXPECT_NE(msg.find("range policy 7"), std::string::npos) << msg;
  // On success the message says what the range policy did ("" inside the box).
  EXPECT_EQ(explain(m, {1.5, 3.5}, IQ_RANGE_CLAMP, IQ_OK), "clamped into the range: 'height' = 3.5 mm (range [1, 3] mm)");
  EXPECT_EQ(explain(m, {0.5, 3.5}, IQ_RANGE_EXTRAPOLATE, IQ_OK),
            "extrapolated: 'radius' = 0.5 mm (range [1, 2] mm), 'height' = 3.5 mm (range [1, 3] mm)");
  EXPECT_EQ(explain(m, {1.5, 2}, IQ_RANGE_ERROR, IQ_OK), "");
  // The status agrees with iq_eval's.
  std::vector<float> pos(3 * iq_vertex_count(m));
  const double out[2] = {1.5, 3.5};
  iq_eval_options err = {IQ_RANGE_ERROR};
  EXPECT_EQ(iq_eval(m, out, 2, &err, pos.data(), pos.size(), nullptr, 0, nullptr), IQ_ERR_OUT_OF_RANGE);
}

TEST(RuntimeMessages, AParameterWithoutUnitIsShownWithoutOne) {
  RomParts parts = cylinderRom();
  parts.params[1].unit = "";
  auto model = openParts(parts);
  ASSERT_TRUE(model);
  EXPECT_EQ(explain(model.get(), {1.5, 3.5}, IQ_RANGE_ERROR, IQ_ERR_OUT_OF_RANGE),
            "parameter 'height' = 3.5 is outside its range [1, 3] (range policy: error)");
  EXPECT_EQ(explain(model.get(), {0.5, 3.5}, IQ_RANGE_CLAMP, IQ_OK),
            "clamped into the range: 'radius' = 0.5 mm (range [1, 2] mm), 'height' = 3.5 (range [1, 3])");
}

TEST(RuntimeMessages, NewStatusesHaveMessages) {
  EXPECT_STRNE(iq_status_message(IQ_ERR_NONFINITE), "unknown status");
  EXPECT_STRNE(iq_status_message(IQ_ERR_CHECKSUM), "unknown status");
  EXPECT_EQ(IQ_ERR_NONFINITE, 12);  // appended: older values keep their numbers
  EXPECT_EQ(IQ_ERR_CHECKSUM, 13);
}
