// `strata world building ROWS COLS [--blocks N] [--out FILE]`: writes a generated world file.
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "cli_command.hpp"
#include "strata/runtime/atomic_text_file.hpp"
#include "strata/runtime/building_world.hpp"
#include "strata/runtime/world_config.hpp"

namespace strata::cli {
namespace {

constexpr const char* kWorldUsage =
    "usage: strata world building ROWS COLS [--blocks N] [--out FILE]\n"
    "  A building of ROWS x COLS rooms (1..20 each) of 4 x 4 cells with one door in every\n"
    "  shared wall; the agent starts in the bottom-left room, N blocks (0..3, default 1) in the\n"
    "  first rooms. Writes the world YAML to FILE (replaced whole) or to standard output.";

int parse_count(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  int value = 0;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty()) {
    throw UsageError{what + " must be a whole number, got '" + text + "'"};
  }
  return value;
}

int run_world(const std::vector<std::string>& args) {
  const Arguments arguments(args, {"--blocks", "--out"}, {});
  const std::vector<std::string>& words = arguments.positionals();
  if (words.empty() || words[0] != "building") {
    throw UsageError{words.empty() ? "which generator? (building)"
                                   : "unknown generator '" + words[0] + "' (known: building)"};
  }
  if (words.size() != 3) throw UsageError{"building needs ROWS and COLS"};
  BuildingOptions options;
  options.rows = parse_count(words[1], "ROWS");
  options.cols = parse_count(words[2], "COLS");
  options.blocks = static_cast<int>(arguments.integer("--blocks", 1));
  std::string yaml;
  try {
    yaml = building_world_yaml(options);
  } catch (const std::invalid_argument& error) {
    throw UsageError{error.what()};
  }
  // What we write must load: the generator and the world checks agree.
  parse_world_config(yaml, "generated building", nullptr);
  const std::string out = arguments.value("--out");
  if (out.empty()) {
    std::cout << yaml;
    return 0;
  }
  try {
    write_text_file_atomically(out, yaml);
  } catch (const OutputFileError& error) {
    std::cerr << "strata world: " << error.what() << "\n";
    return 1;
  }
  std::cerr << "wrote " << out << " (" << options.rows * options.cols << " rooms, "
            << options.blocks << " blocks)\n";
  return 0;
}

const Registration world_registration("world", Command{"generate world files (building)",
                                                       kWorldUsage, run_world});

}  // namespace
}  // namespace strata::cli
