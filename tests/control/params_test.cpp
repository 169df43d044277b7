#include "control/params.h"

#include <gtest/gtest.h>

#include "control/random.h"
#include "control/registry.h"

namespace swarmsim {
namespace {

struct Knobs {
  double gain = 0.5;
  long steps = 10;
  bool loud = false;
  std::string mode = "fast";
};

ParamSchema<Knobs> knobsSchema() {
  return ParamSchema<Knobs>()
      .number("gain", &Knobs::gain, "a gain (1)", 0, 1)
      .integer("steps", &Knobs::steps, "steps (control steps)", 1, 100)
      .boolean("loud", &Knobs::loud, "whether to shout")
      .choice("mode", &Knobs::mode, {"fast", "slow"}, "how to go");
}

TEST(ParamSchema, AppliesTypedValuesAndKeepsDefaults) {
  Knobs k;
  EXPECT_TRUE(knobsSchema().apply({{"gain", "0.25"}, {"mode", "slow"}}, k).empty());
  EXPECT_EQ(k.gain, 0.25);
  EXPECT_EQ(k.mode, "slow");
  EXPECT_EQ(k.steps, 10);
}

TEST(ParamSchema, ReportsEachBadEntryByIndex) {
  Knobs k;
  const auto errors = knobsSchema().apply(
      {{"gain", "2"}, {"steps", "1.5"}, {"loud", "yes"}, {"mode", "warp"}, {"colour", "red"}}, k);
  ASSERT_EQ(errors.size(), 5u);
  for (std::size_t i = 0; i < errors.size(); ++i) EXPECT_EQ(errors[i].entry, i);
  EXPECT_NE(errors[0].message.find("outside [0, 1]"), std::string::npos);
  EXPECT_NE(errors[1].message.find("expected an integer"), std::string::npos);
  EXPECT_NE(errors[2].message.find("expected true or false"), std::string::npos);
  EXPECT_NE(errors[3].message.find("fast|slow"), std::string::npos);
  EXPECT_NE(errors[4].message.find("valid: gain, steps, loud, mode"), std::string::npos);
}

TEST(ParamSchema, RejectsARepeatedKeyAndNonFiniteNumbers) {
  Knobs k;
  EXPECT_EQ(knobsSchema().apply({{"gain", "0.1"}, {"gain", "0.2"}}, k).size(), 1u);
  EXPECT_EQ(knobsSchema().apply({{"gain", "nan"}}, k).size(), 1u);
}

TEST(ParamSchema, DescribesItselfForListing) {
  const auto schema = knobsSchema();
  const auto& info = schema.info();
  ASSERT_EQ(info.size(), 4u);
  EXPECT_EQ(info[0].default_text, "0.5");
  EXPECT_EQ(info[0].range_text, "[0, 1]");
  EXPECT_EQ(info[3].range_text, "fast|slow");
}

struct Widget {
  virtual ~Widget() = default;
  virtual double value() const = 0;
};
struct ScaledWidget : Widget {
  ScaledWidget(const Knobs& k, double base) : v(k.gain * base) {}
  double value() const override { return v; }
  double v;
};

TEST(Registry, BuildsFromCheckedEntriesAndListsNames) {
  Registry<Widget, double> registry;
  registry.add<ScaledWidget, Knobs>("scaled", "a scaled widget", knobsSchema());
  const auto* type = registry.find("scaled");
  ASSERT_NE(type, nullptr);
  EXPECT_EQ(registry.find("missing"), nullptr);
  EXPECT_TRUE(type->check({{"gain", "0.5"}}).empty());
  EXPECT_EQ(type->create({{"gain", "0.5"}}, 4.0)->value(), 2.0);
  EXPECT_EQ(registry.names(), std::vector<std::string>{"scaled"});
}

TEST(RandomStream, IsReproducibleAndUniform) {
  RandomStream a(42), b(42), c(43);
  double sum = 0;
  bool differs = false;
  for (int i = 0; i < 10000; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    differs |= x != c.uniform();
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
    sum += x;
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(sum / 10000, 0.5, 0.01);
  for (int i = 0; i < 1000; ++i) {
    const auto k = a.uniformInt(0, 3);
    ASSERT_GE(k, 0);
    ASSERT_LE(k, 3);
  }
}

}  // namespace
}  // namespace swarmsim
