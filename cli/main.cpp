// The `strata` program: dispatches to the registered subcommands.
#include <exception>
#include <iostream>

#include "cli_command.hpp"

namespace strata::cli {

std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> commands;
  return commands;
}

Registration::Registration(const std::string& name, Command command) {
  registry()[name] = std::move(command);
}

Arguments::Arguments(const std::vector<std::string>& args, const std::vector<std::string>& value_flags,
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

bool Arguments::has(const std::string& flag) const { return values_.count(flag) != 0; }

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

}  // namespace strata::cli

namespace {

int print_help() {
  std::cout << "usage: strata <command> [options]\n\ncommands:\n";
  for (const auto& [name, command] : strata::cli::registry()) {
    std::cout << "  " << name << std::string(name.size() < 10 ? 10 - name.size() : 1, ' ') << command.summary
              << "\n";
  }
  std::cout << "\n`strata help <command>` shows a command's options.\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
    if (args.size() >= 2) {
      const auto it = strata::cli::registry().find(args[1]);
      if (it != strata::cli::registry().end()) {
        std::cout << it->second.usage << "\n";
        return 0;
      }
    }
    return args.empty() ? (print_help(), 2) : print_help();
  }
  const auto it = strata::cli::registry().find(args[0]);
  if (it == strata::cli::registry().end()) {
    std::cerr << "strata: unknown command '" << args[0] << "'\n";
    print_help();
    return 2;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    return it->second.run(rest);
  } catch (const strata::cli::UsageError& error) {
    std::cerr << "strata " << args[0] << ": " << error.message << "\n\n" << it->second.usage << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "strata " << args[0] << ": error: " << error.what() << "\n";
    return 1;
  }
}
