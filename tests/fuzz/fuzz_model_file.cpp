// libFuzzer target: a grounder's model loader (the real plugin class, compiled in) reading any
// bytes either loads a model that then grounds text, or throws ModelFileError; nothing else
// (crash, other exception, UB, unbounded allocation).
//
// The first input byte picks the mode: odd = the bytes are the whole file (container parsing);
// even = the bytes are the payload, wrapped in a container with a valid checksum, so the
// fuzzer reaches the grounder's own parsing past the checksum.
//
// Built once per grounder with STRATA_FUZZ_GROUNDER_HEADER, _CLASS and _NAMESPACE defined.
// With STRATA_FUZZ_SEED_DIR set, LLVMFuzzerInitialize first trains a tiny model with the real
// train() and save() and writes it there as seeds (both modes).
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include "strata/model_file.hpp"
#include STRATA_FUZZ_GROUNDER_HEADER
#ifdef STRATA_FUZZ_GROUNDER_HEADER2
#include STRATA_FUZZ_GROUNDER_HEADER2
#endif

namespace {

namespace fs = std::filesystem;
using Grounder = STRATA_FUZZ_GROUNDER_CLASS;
namespace grounder_ns = STRATA_FUZZ_GROUNDER_NAMESPACE;

// The container layout documented in strata/model_file.hpp.
std::string container(const std::string& payload) {
  strata::BinaryWriter writer;
  writer.u32(1);
  writer.str(grounder_ns::kPluginName);
  writer.u32(grounder_ns::kModelFormatVersion);
  writer.u64(payload.size());
  std::string bytes = std::string("STRATAMF") + writer.bytes() + payload;
  std::uint64_t hash = 1469598103934665603ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  strata::BinaryWriter trailer;
  trailer.u64(hash);
  return bytes + trailer.bytes();
}

std::unique_ptr<Grounder> configured(const std::map<std::string, strata::ParameterValue>& given) {
  auto grounder = std::make_unique<Grounder>();
  grounder->configure(strata::PluginContext{},
                      strata::ParameterValues::validate(Grounder::parameter_schema(), given));
  return grounder;
}

void write_file(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

void write_seeds(const fs::path& directory) {
  strata::TrainingData data;
  data.inventory.classes = {{strata::Level::kL0, "goNorth"},
                            {strata::Level::kL1, "agentInRoom agent0 room1"},
                            {strata::Level::kL2, "agentInRegion agent0 roomIsRed"}};
  for (int repeat = 0; repeat < 4; ++repeat) {
    data.examples.push_back({"go north", strata::Level::kL0, "goNorth"});
    data.examples.push_back(
        {"enter the green room", strata::Level::kL1, "agentInRoom agent0 room1"});
    data.examples.push_back(
        {"go to the red room", strata::Level::kL2, "agentInRegion agent0 roomIsRed"});
  }
  std::map<std::string, strata::ParameterValue> small;
  for (const strata::ParameterSpec& spec : Grounder::parameter_schema()) {
    if (spec.name == "epochs") small[spec.name] = std::int64_t{2};
    if (spec.name == "embedding_size" || spec.name == "gru_size" || spec.name == "hidden1_size" ||
        spec.name == "hidden2_size" || spec.name == "level_hidden_size" ||
        spec.name == "hidden_size")
      small[spec.name] = std::int64_t{4};
  }
  const std::unique_ptr<Grounder> grounder = configured(small);
  grounder->train(data, strata::TrainOptions{});
  fs::create_directories(directory);
  const fs::path model = directory / "trained.model.tmp";
  grounder->save(model);
  const std::string payload =
      strata::read_model_file(model, grounder_ns::kPluginName, grounder_ns::kModelFormatVersion);
  std::ifstream in(model, std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::remove(model);
  write_file(directory / "payload_of_a_trained_model", std::string(1, '\0') + payload);
  write_file(directory / "file_of_a_trained_model", std::string(1, '\1') + file);
}

// An in-memory regular file the loader opens by path (/proc/self/fd/N), rewritten per input.
class MemoryFile {
 public:
  MemoryFile() : fd_(::memfd_create("strata_fuzz_model", MFD_CLOEXEC)) {
    if (fd_ < 0) std::abort();
  }
  fs::path write(const std::string& bytes) {
    if (::ftruncate(fd_, 0) != 0 ||
        ::pwrite(fd_, bytes.data(), bytes.size(), 0) != static_cast<ssize_t>(bytes.size()))
      std::abort();
    return "/proc/self/fd/" + std::to_string(fd_);
  }

 private:
  int fd_;
};

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* directory = std::getenv("STRATA_FUZZ_SEED_DIR")) write_seeds(directory);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static MemoryFile memory;
  static const std::unique_ptr<Grounder> grounder = configured({});
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  const fs::path file = memory.write((data[0] & 1) != 0 ? bytes : container(bytes));
  try {
    grounder->load(file);
  } catch (const strata::ModelFileError&) {
    return 0;
  }
  // A model that loaded must ground without failing.
  static const strata::GroundingWorld world = strata::paper_grounding_world();
  for (const char* text : {"go to the red room", "", "north north north x y z", "the"}) {
    for (const strata::GroundingHypothesis& hypothesis :
         grounder->ground(text, world, 5).hypotheses) {
      if (!(hypothesis.probability >= 0.0 && hypothesis.probability <= 1.0 + 1e-6)) std::abort();
    }
  }
  return 0;
}
