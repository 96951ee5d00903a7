// Parameter validation: the messages a user sees for unknown keys, wrong types and ranges.
#include "strata/parameters.hpp"

#include <gtest/gtest.h>

#include "strata/failure.hpp"

namespace strata {
namespace {

ParameterSchema schema() {
  ParameterSpec slip{"slip", ParameterType::kDouble, "slip probability", 0.0, 0.0, 0.99, {}};
  ParameterSpec seed{"seed", ParameterType::kInt, "seed", std::int64_t{1}, 0.0, std::nullopt, {}};
  ParameterSpec mode{"mode", ParameterType::kString,       "mode", std::string("sample"), {},
                     {},     {"sample", "weighted_margin"}};
  ParameterSpec model{"model", ParameterType::kString, "model file", std::nullopt, {}, {}, {}};
  return {slip, seed, mode, model};
}

std::string validation_error_of(const std::map<std::string, ParameterValue>& given) {
  try {
    (void)ParameterValues::validate(schema(), given);
  } catch (const ParameterError& error) {
    return error.what();
  }
  return "";
}

TEST(Parameters, FillsDefaultsAndWidensIntsToDoubles) {
  const ParameterValues values = ParameterValues::validate(
      schema(), {{"model", std::string("m.bin")}, {"slip", std::int64_t{0}}});
  EXPECT_EQ(values.get_double("slip"), 0.0);
  EXPECT_EQ(values.get_int("seed"), 1);
  EXPECT_EQ(values.get_string("mode"), "sample");
  EXPECT_EQ(values.get_string("model"), "m.bin");
}

TEST(Parameters, ErrorsNameTheKeyTheValueAndWhatWasExpected) {
  EXPECT_NE(validation_error_of({{"model", std::string("x")}, {"slipp", 0.1}})
                .find("unknown parameter 'slipp'"),
            std::string::npos);
  const std::string range = validation_error_of({{"model", std::string("x")}, {"slip", 1.5}});
  EXPECT_NE(range.find("'slip'"), std::string::npos) << range;
  EXPECT_NE(range.find("1.5"), std::string::npos) << range;
  EXPECT_NE(range.find("double in [0"), std::string::npos) << range;
  const std::string choice =
      validation_error_of({{"model", std::string("x")}, {"mode", std::string("greedy")}});
  EXPECT_NE(choice.find("one of sample weighted_margin"), std::string::npos) << choice;
  const std::string type =
      validation_error_of({{"model", std::string("x")}, {"seed", std::string("abc")}});
  EXPECT_NE(type.find("'abc' is not a int"), std::string::npos) << type;
  EXPECT_NE(validation_error_of({}).find("missing required parameter 'model'"), std::string::npos);
}

TEST(Parameters, ParsesTextAsTheDeclaredType) {
  const ParameterSchema specs = schema();
  EXPECT_EQ(std::get<double>(ParameterValues::parse_text(specs[0], "0.25")), 0.25);
  EXPECT_EQ(std::get<std::int64_t>(ParameterValues::parse_text(specs[1], "42")), 42);
  EXPECT_THROW((void)ParameterValues::parse_text(specs[1], "4x2"), ParameterError);
  EXPECT_THROW((void)ParameterValues::parse_text(specs[0], "nan"), ParameterError);
}

TEST(Parameters, NamedConstructorsDeclareTypeDefaultAndRange) {
  const ParameterSchema declared = {
      ParameterSpec::integer("budget", "backups", 100, 1, 1000),
      ParameterSpec::real("gamma", "discount", 0.99, 0.0, 1.0),
      ParameterSpec::boolean("verbose", "talk", false),
      ParameterSpec::text("heuristic", "bound", "manhattan", {"manhattan", "none"}),
      ParameterSpec::required("model", ParameterType::kString, "model file")};
  const ParameterValues values =
      ParameterValues::validate(declared, {{"model", std::string("m.bin")}});
  EXPECT_EQ(values.get_int("budget"), 100);
  EXPECT_DOUBLE_EQ(values.get_double("gamma"), 0.99);
  EXPECT_FALSE(values.get_bool("verbose"));
  EXPECT_EQ(values.get_string("heuristic"), "manhattan");
  EXPECT_THROW(ParameterValues::validate(
                   declared, {{"model", std::string("m")}, {"budget", std::int64_t{0}}}),
               ParameterError);
  EXPECT_THROW(ParameterValues::validate(
                   declared, {{"model", std::string("m")}, {"heuristic", std::string("x")}}),
               ParameterError);
  EXPECT_THROW(ParameterValues::validate(declared, {}), ParameterError);  // model is required
}

TEST(Failures, EveryKindHasAStableNameThatParsesBack) {
  for (int k = 0; k <= static_cast<int>(FailureKind::kInternal); ++k) {
    const FailureKind kind = static_cast<FailureKind>(k);
    const std::string name = to_string(kind);
    EXPECT_NE(name, "unknown") << k;
    ASSERT_TRUE(parse_failure_kind(name).has_value()) << name;
    EXPECT_EQ(*parse_failure_kind(name), kind);
  }
  EXPECT_EQ(to_string(FailureKind::kNoPlanInBudget), "no_plan_in_budget");
  EXPECT_FALSE(parse_failure_kind("stuck").has_value());
}

}  // namespace
}  // namespace strata
