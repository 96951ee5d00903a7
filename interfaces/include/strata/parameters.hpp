#pragma once
/// @file
/// Plugin parameter schemas and validated values.

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "strata/export.hpp"

namespace strata {

enum class ParameterType : int { kBool = 0, kInt = 1, kDouble = 2, kString = 3 };

STRATA_EXPORT std::string to_string(ParameterType type);

using ParameterValue = std::variant<bool, std::int64_t, double, std::string>;

/// One declared parameter. Defaults are typed values; `choices` restricts strings.
struct ParameterSpec {
  std::string name;
  ParameterType type = ParameterType::kString;
  std::string description;
  std::optional<ParameterValue> default_value;  ///< none = required
  std::optional<double> minimum;                ///< kInt / kDouble; kString: least length
  std::optional<double> maximum;
  std::vector<std::string> choices;  ///< kString; empty = any

  /// Named constructors: the one way plugins declare their parameters.
  /// An integer with a default and an inclusive range (nullopt = unbounded on that side).
  STRATA_EXPORT static ParameterSpec integer(std::string name, std::string description,
                                             std::int64_t default_value,
                                             std::optional<double> minimum = std::nullopt,
                                             std::optional<double> maximum = std::nullopt);
  /// A real number with a default and an inclusive range.
  STRATA_EXPORT static ParameterSpec real(std::string name, std::string description,
                                          double default_value,
                                          std::optional<double> minimum = std::nullopt,
                                          std::optional<double> maximum = std::nullopt);
  STRATA_EXPORT static ParameterSpec boolean(std::string name, std::string description,
                                             bool default_value);
  /// A string with a default; `choices` non-empty restricts it to those values.
  STRATA_EXPORT static ParameterSpec text(std::string name, std::string description,
                                          std::string default_value,
                                          std::vector<std::string> choices = {});
  /// A parameter without a default: the world file must give it.
  STRATA_EXPORT static ParameterSpec required(std::string name, ParameterType type,
                                              std::string description);
};

using ParameterSchema = std::vector<ParameterSpec>;

/// Raised when a parameter is missing, of the wrong type or out of range.
class STRATA_EXPORT ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  // Out of line: the vtable and destructor live in the SDK, so an error a plugin threw
  // can be destroyed after the plugin is unloaded.
  ~ParameterError() override;
};

/// Validated parameter values: every schema entry present (defaults filled in).
class STRATA_EXPORT ParameterValues {
 public:
  ParameterValues() = default;
  /// Validates `given` against `schema`: unknown keys, wrong types, out-of-range values and
  /// missing required keys throw ParameterError naming the key, the value and what was expected.
  static ParameterValues validate(const ParameterSchema& schema,
                                  const std::map<std::string, ParameterValue>& given);
  /// Parses a textual value (from YAML or the command line) as the spec's type.
  static ParameterValue parse_text(const ParameterSpec& spec, const std::string& text);

  bool has(const std::string& name) const;
  bool get_bool(const std::string& name) const;
  std::int64_t get_int(const std::string& name) const;
  double get_double(const std::string& name) const;
  const std::string& get_string(const std::string& name) const;
  const std::map<std::string, ParameterValue>& all() const { return values_; }
  void set(const std::string& name, ParameterValue value) { values_[name] = std::move(value); }

 private:
  std::map<std::string, ParameterValue> values_;
};

STRATA_EXPORT std::string to_string(const ParameterValue& value);

}  // namespace strata
