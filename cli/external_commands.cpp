// Finding and running `strata-<name>` programs (see external_commands.hpp).
#include "external_commands.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <system_error>

#include "strata/command_line.hpp"
#include "strata/runtime/plugin_loader.hpp"

namespace strata::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPrefix = "strata-";

bool is_executable_file(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error) && ::access(path.c_str(), X_OK) == 0;
}

}  // namespace

std::vector<fs::path> external_command_path() {
  std::vector<fs::path> path;
  if (const fs::path own = executable_dir(); !own.empty()) path.push_back(own);
  for (const fs::path& entry : PluginLoader::default_search_path()) path.push_back(entry);
  if (const char* env = std::getenv("PATH")) {
    std::stringstream entries(env);
    std::string entry;
    while (std::getline(entries, entry, ':')) {
      if (!entry.empty()) path.emplace_back(entry);
    }
  }
  std::vector<fs::path> unique;
  for (const fs::path& entry : path) {
    if (std::find(unique.begin(), unique.end(), entry) == unique.end()) unique.push_back(entry);
  }
  return unique;
}

std::optional<fs::path> find_external_command(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos) return std::nullopt;
  for (const fs::path& folder : external_command_path()) {
    const fs::path candidate = folder / (kPrefix + name);
    if (is_executable_file(candidate)) return candidate;
  }
  return std::nullopt;
}

std::map<std::string, fs::path> external_commands() {
  std::map<std::string, fs::path> found;
  for (const fs::path& folder : external_command_path()) {
    std::error_code error;
    for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
      const std::string file = it->path().filename().string();
      if (file.rfind(kPrefix, 0) != 0 || file.size() == std::strlen(kPrefix)) continue;
      if (!is_executable_file(it->path())) continue;
      found.emplace(file.substr(std::strlen(kPrefix)), it->path());
    }
  }
  return found;
}

int run_external(const fs::path& program, const std::vector<std::string>& args) {
  // The external program may run `strata` again (e.g. `strata serve`): the same one as this.
  std::error_code error;
  if (const fs::path self = fs::read_symlink("/proc/self/exe", error); !error)
    ::setenv("STRATA_CLI", self.c_str(), 1);
  std::vector<std::string> words{program.string()};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  ::execv(program.c_str(), argv.data());
  std::cerr << "strata: cannot run " << program.string() << ": " << std::strerror(errno) << "\n";
  return 127;
}

}  // namespace strata::cli
