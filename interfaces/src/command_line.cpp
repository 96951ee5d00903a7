// Flag parsing and the run loop of one command, for `strata` and `strata-<name>` programs.
#include "strata/command_line.hpp"

#include <cstdlib>
#include <exception>
#include <iostream>
#include <system_error>

namespace strata::cli {

std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> commands;
  return commands;
}

Registration::Registration(const std::string& name, Command command) {
  registry()[name] = std::move(command);
}

Arguments::Arguments(const std::vector<std::string>& args,
                     const std::vector<std::string>& value_flags,
                     const std::vector<std::string>& bool_flags) {
  const auto contains = [](const std::vector<std::string>& list, const std::string& item) {
    for (const std::string& entry : list) {
      if (entry == item) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.size() > 2 && arg.rfind("--", 0) == 0) {
      std::string name = arg;
      std::string inline_value;
      bool has_inline = false;
      if (const std::size_t eq = arg.find('='); eq != std::string::npos) {
        name = arg.substr(0, eq);
        inline_value = arg.substr(eq + 1);
        has_inline = true;
      }
      if (contains(value_flags, name)) {
        if (has_inline) {
          values_[name] = inline_value;
        } else if (i + 1 < args.size()) {
          values_[name] = args[++i];
        } else {
          throw UsageError{name + " needs a value"};
        }
      } else if (contains(bool_flags, name) && !has_inline) {
        values_[name] = "true";
      } else {
        throw UsageError{"unknown option " + name};
      }
    } else {
      positionals_.push_back(arg);
    }
  }
}

bool Arguments::has(const std::string& flag) const {
  return values_.count(flag) != 0;
}

std::string Arguments::value(const std::string& flag, const std::string& fallback) const {
  const auto it = values_.find(flag);
  return it == values_.end() ? fallback : it->second;
}

long long Arguments::integer(const std::string& flag, long long fallback) const {
  if (!has(flag)) return fallback;
  const std::string text = value(flag);
  try {
    std::size_t used = 0;
    const long long parsed = std::stoll(text, &used);
    if (used == text.size()) return parsed;
  } catch (const std::exception&) {
  }
  throw UsageError{flag + ": expected an integer, got '" + text + "'"};
}

double Arguments::number(const std::string& flag, double fallback) const {
  if (!has(flag)) return fallback;
  const std::string text = value(flag);
  try {
    std::size_t used = 0;
    const double parsed = std::stod(text, &used);
    if (used == text.size()) return parsed;
  } catch (const std::exception&) {
  }
  throw UsageError{flag + ": expected a number, got '" + text + "'"};
}

int run_command(const std::string& shown_name, const Command& command,
                const std::vector<std::string>& args) {
  try {
    return command.run(args);
  } catch (const UsageError& error) {
    std::cerr << "strata " << shown_name << ": " << error.message << "\n\n"
              << command.usage << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "strata " << shown_name << ": error: " << error.what() << "\n";
    return 1;
  }
}

int run_external_command(int argc, char** argv) {
  std::string shown_name = argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "";
  if (shown_name.rfind("strata-", 0) == 0) shown_name = shown_name.substr(7);
  for (char& c : shown_name) {
    if (c == '-') c = ' ';
  }
  if (registry().size() != 1) {
    std::cerr << "strata " << shown_name << ": an external command program registers exactly one "
              << "command, this one has " << registry().size() << "\n";
    return 1;
  }
  const Command& command = registry().begin()->second;
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << command.usage << "\n";
    return 0;
  }
  return run_command(shown_name, command, args);
}

std::filesystem::path strata_program() {
  if (const char* given = std::getenv("STRATA_CLI"); given != nullptr && *given != '\0')
    return given;
  const std::filesystem::path beside = executable_dir() / "strata";
  std::error_code error;
  if (!executable_dir().empty() && std::filesystem::exists(beside, error)) return beside;
  return "strata";
}

}  // namespace strata::cli
