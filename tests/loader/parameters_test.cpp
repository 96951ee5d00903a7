// Parameter validation: the messages a user sees for unknown keys, wrong types and ranges.
#include <gtest/gtest.h>

#include "strata/parameters.hpp"

namespace strata {
namespace {

ParameterSchema schema() {
  ParameterSpec slip{"slip", ParameterType::kDouble, "slip probability", 0.0, 0.0, 0.99, {}};
  ParameterSpec seed{"seed", ParameterType::kInt, "seed", std::int64_t{1}, 0.0, std::nullopt, {}};
  ParameterSpec mode{"mode", ParameterType::kString, "mode", std::string("sample"), {}, {}, {"sample", "weighted_margin"}};
  ParameterSpec model{"model", ParameterType::kString, "model file", std::nullopt, {}, {}, {}};
  return {slip, seed, mode, model};
}

std::string error_of(const std::map<std::string, ParameterValue>& given) {
  try {
    (void)ParameterValues::validate(schema(), given);
  } catch (const ParameterError& error) {
    return error.what();
  }
  return "";
}

TEST(Parameters, FillsDefaultsAndWidensIntsToDoubles) {
  const ParameterValues values = ParameterValues::validate(schema(), {{"model", std::string("m.bin")}, {"slip", std::int64_t{0}}});
  EXPECT_EQ(values.get_double("slip"), 0.0);
  EXPECT_EQ(values.get_int("seed"), 1);
  EXPECT_EQ(values.get_string("mode"), "sample");
  EXPECT_EQ(values.get_string("model"), "m.bin");
}

TEST(Parameters, ErrorsNameTheKeyTheValueAndWhatWasExpected) {
  EXPECT_NE(error_of({{"model", std::string("x")}, {"slipp", 0.1}}).find("unknown parameter 'slipp'"), std::string::npos);
  const std::string range = error_of({{"model", std::string("x")}, {"slip", 1.5}});
  EXPECT_NE(range.find("'slip'"), std::string::npos) << range;
  EXPECT_NE(range.find("1.5"), std::string::npos) << range;
  EXPECT_NE(range.find("double in [0"), std::string::npos) << range;
  const std::string choice = error_of({{"model", std::string("x")}, {"mode", std::string("greedy")}});
  EXPECT_NE(choice.find("one of sample weighted_margin"), std::string::npos) << choice;
  const std::string type = error_of({{"model", std::string("x")}, {"seed", std::string("abc")}});
  EXPECT_NE(type.find("'abc' is not a int"), std::string::npos) << type;
  EXPECT_NE(error_of({}).find("missing required parameter 'model'"), std::string::npos);
}

TEST(Parameters, ParsesTextAsTheDeclaredType) {
  const ParameterSchema specs = schema();
  EXPECT_EQ(std::get<double>(ParameterValues::parse_text(specs[0], "0.25")), 0.25);
  EXPECT_EQ(std::get<std::int64_t>(ParameterValues::parse_text(specs[1], "42")), 42);
  EXPECT_THROW((void)ParameterValues::parse_text(specs[1], "4x2"), ParameterError);
  EXPECT_THROW((void)ParameterValues::parse_text(specs[0], "nan"), ParameterError);
}

}  // namespace
}  // namespace strata
