// Validation of plugin parameters against their declared schema.
#include "strata/parameters.hpp"

#include <cmath>
#include <sstream>
#include <utility>

namespace strata {

std::string to_string(ParameterType type) {
  switch (type) {
    case ParameterType::kBool: return "bool";
    case ParameterType::kInt: return "int";
    case ParameterType::kDouble: return "double";
    case ParameterType::kString: return "string";
  }
  return "?";
}

std::string to_string(const ParameterValue& value) {
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const std::int64_t* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const double* d = std::get_if<double>(&value)) {
    std::ostringstream out;
    out << *d;
    return out.str();
  }
  return std::get<std::string>(value);
}

ParameterSpec ParameterSpec::integer(std::string name, std::string description,
                                     std::int64_t default_value, std::optional<double> minimum,
                                     std::optional<double> maximum) {
  return ParameterSpec{std::move(name),
                       ParameterType::kInt,
                       std::move(description),
                       default_value,
                       minimum,
                       maximum,
                       {}};
}

ParameterSpec ParameterSpec::real(std::string name, std::string description, double default_value,
                                  std::optional<double> minimum, std::optional<double> maximum) {
  return ParameterSpec{std::move(name),
                       ParameterType::kDouble,
                       std::move(description),
                       default_value,
                       minimum,
                       maximum,
                       {}};
}

ParameterSpec ParameterSpec::boolean(std::string name, std::string description,
                                     bool default_value) {
  return ParameterSpec{std::move(name),
                       ParameterType::kBool,
                       std::move(description),
                       default_value,
                       std::nullopt,
                       std::nullopt,
                       {}};
}

ParameterSpec ParameterSpec::text(std::string name, std::string description,
                                  std::string default_value, std::vector<std::string> choices) {
  return ParameterSpec{std::move(name),          ParameterType::kString, std::move(description),
                       std::move(default_value), std::nullopt,           std::nullopt,
                       std::move(choices)};
}

ParameterSpec ParameterSpec::required(std::string name, ParameterType type,
                                      std::string description) {
  return ParameterSpec{std::move(name), type, std::move(description), std::nullopt, std::nullopt,
                       std::nullopt,    {}};
}

namespace {

std::string describe_expected(const ParameterSpec& spec) {
  std::ostringstream out;
  out << to_string(spec.type);
  if (spec.type == ParameterType::kString) {
    if (spec.minimum)
      out << " of at least " << static_cast<long long>(*spec.minimum) << " characters";
  } else if (spec.minimum || spec.maximum) {
    out << " in [" << (spec.minimum ? std::to_string(*spec.minimum) : "-inf") << ", "
        << (spec.maximum ? std::to_string(*spec.maximum) : "inf") << "]";
  }
  if (!spec.choices.empty()) {
    out << " (one of";
    for (const std::string& choice : spec.choices) out << " " << choice;
    out << ")";
  }
  return out.str();
}

// Converts a given value to the spec's type (ints widen to doubles), or throws.
ParameterValue coerce(const ParameterSpec& spec, const ParameterValue& value) {
  const auto fail = [&]() -> ParameterValue {
    throw ParameterError("parameter '" + spec.name + "': value '" + to_string(value) +
                         "' is not a " + describe_expected(spec));
  };
  ParameterValue result;
  switch (spec.type) {
    case ParameterType::kBool:
      if (!std::holds_alternative<bool>(value)) return fail();
      result = value;
      break;
    case ParameterType::kInt:
      if (!std::holds_alternative<std::int64_t>(value)) return fail();
      result = value;
      break;
    case ParameterType::kDouble:
      if (const std::int64_t* i = std::get_if<std::int64_t>(&value)) {
        result = static_cast<double>(*i);
      } else if (std::holds_alternative<double>(value)) {
        result = value;
      } else {
        return fail();
      }
      if (!std::isfinite(std::get<double>(result))) return fail();
      break;
    case ParameterType::kString:
      if (!std::holds_alternative<std::string>(value)) return fail();
      if (spec.minimum && static_cast<double>(std::get<std::string>(value).size()) < *spec.minimum)
        return fail();
      result = value;
      break;
  }
  double numeric = 0.0;
  bool is_numeric = false;
  if (const std::int64_t* i = std::get_if<std::int64_t>(&result)) {
    numeric = static_cast<double>(*i);
    is_numeric = true;
  } else if (const double* d = std::get_if<double>(&result)) {
    numeric = *d;
    is_numeric = true;
  }
  if (is_numeric &&
      ((spec.minimum && numeric < *spec.minimum) || (spec.maximum && numeric > *spec.maximum))) {
    return fail();
  }
  if (!spec.choices.empty()) {
    const std::string& text = std::get<std::string>(result);
    bool found = false;
    for (const std::string& choice : spec.choices) found = found || choice == text;
    if (!found) return fail();
  }
  return result;
}

}  // namespace

ParameterValue ParameterValues::parse_text(const ParameterSpec& spec, const std::string& text) {
  const auto fail = [&]() -> ParameterValue {
    throw ParameterError("parameter '" + spec.name + "': value '" + text + "' is not a " +
                         describe_expected(spec));
  };
  switch (spec.type) {
    case ParameterType::kBool:
      if (text == "true" || text == "True" || text == "yes" || text == "on")
        return coerce(spec, true);
      if (text == "false" || text == "False" || text == "no" || text == "off")
        return coerce(spec, false);
      return fail();
    case ParameterType::kInt: {
      std::size_t used = 0;
      long long parsed = 0;
      try {
        parsed = std::stoll(text, &used);
      } catch (const std::exception&) {
        return fail();
      }
      if (used != text.size()) return fail();
      return coerce(spec, static_cast<std::int64_t>(parsed));
    }
    case ParameterType::kDouble: {
      std::size_t used = 0;
      double parsed = 0.0;
      try {
        parsed = std::stod(text, &used);
      } catch (const std::exception&) {
        return fail();
      }
      if (used != text.size()) return fail();
      return coerce(spec, parsed);
    }
    case ParameterType::kString: return coerce(spec, text);
  }
  return fail();
}

ParameterValues ParameterValues::validate(const ParameterSchema& schema,
                                          const std::map<std::string, ParameterValue>& given) {
  ParameterValues values;
  for (const auto& [name, value] : given) {
    const ParameterSpec* spec = nullptr;
    for (const ParameterSpec& candidate : schema) {
      if (candidate.name == name) spec = &candidate;
    }
    if (spec == nullptr) {
      std::string known;
      for (const ParameterSpec& candidate : schema)
        known += (known.empty() ? "" : ", ") + candidate.name;
      throw ParameterError("unknown parameter '" + name + "' (this plugin takes: " +
                           (known.empty() ? "no parameters" : known) + ")");
    }
    values.values_[name] = coerce(*spec, value);
  }
  for (const ParameterSpec& spec : schema) {
    if (values.values_.count(spec.name) != 0) continue;
    if (!spec.default_value) {
      throw ParameterError("missing required parameter '" + spec.name + "' (" +
                           describe_expected(spec) + ": " + spec.description + ")");
    }
    values.values_[spec.name] = coerce(spec, *spec.default_value);
  }
  return values;
}

bool ParameterValues::has(const std::string& name) const {
  return values_.count(name) != 0;
}

namespace {
template <class T>
const T& typed(const std::map<std::string, ParameterValue>& values, const std::string& name) {
  const auto it = values.find(name);
  if (it == values.end()) throw ParameterError("no parameter '" + name + "'");
  const T* value = std::get_if<T>(&it->second);
  if (value == nullptr) throw ParameterError("parameter '" + name + "' has another type");
  return *value;
}
}  // namespace

bool ParameterValues::get_bool(const std::string& name) const {
  return typed<bool>(values_, name);
}
std::int64_t ParameterValues::get_int(const std::string& name) const {
  return typed<std::int64_t>(values_, name);
}
double ParameterValues::get_double(const std::string& name) const {
  return typed<double>(values_, name);
}
const std::string& ParameterValues::get_string(const std::string& name) const {
  return typed<std::string>(values_, name);
}

ParameterError::~ParameterError() = default;

}  // namespace strata
