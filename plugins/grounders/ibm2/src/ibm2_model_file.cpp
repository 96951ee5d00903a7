// IBM2 model payload: settings, inventory, vocabularies and the three tables.
#include "strata_ibm2/ibm2_model_file.hpp"

#include <limits>
#include <stdexcept>

#include "strata/model_file.hpp"

namespace strata::ibm2 {

namespace {

void write_strings(BinaryWriter* writer, const std::vector<std::string>& strings) {
  writer->u64(strings.size());
  for (const std::string& text : strings) writer->str(text);
}

std::vector<std::string> read_strings(BinaryReader* reader, std::uint64_t limit) {
  const std::uint64_t count = reader->u64();
  if (count > limit)
    throw ModelFileError("list of " + std::to_string(count) + " strings is implausibly long");
  std::vector<std::string> strings;
  strings.reserve(count);
  for (std::uint64_t i = 0; i < count; ++i) strings.push_back(reader->str());
  return strings;
}

int read_dimension(BinaryReader* reader, const char* what) {
  const std::uint32_t value = reader->u32();
  if (value > 1'000'000U)
    throw ModelFileError(std::string(what) + " " + std::to_string(value) + " is implausible");
  return static_cast<int>(value);
}

}  // namespace

void save_model(const Ibm2Model& model, const std::filesystem::path& file) {
  BinaryWriter writer;
  const ModelSettings& settings = model.settings();
  writer.u32(static_cast<std::uint32_t>(settings.tokenizer));
  writer.u32(settings.level_tag ? 1U : 0U);
  writer.u32(settings.shuffle_seed);
  writer.u64(settings.sampling_seed);
  writer.u32(static_cast<std::uint32_t>(settings.schedule.ibm1_iterations));
  writer.u32(static_cast<std::uint32_t>(settings.schedule.ibm2_iterations));
  writer.u64(model.inventory().classes.size());
  for (const auto& [level, label] : model.inventory().classes) {
    writer.u32(static_cast<std::uint32_t>(level));
    writer.str(label);
  }
  write_strings(&writer, model.english_words());
  write_strings(&writer, model.source_words());
  const Ibm2Tables& tables = model.tables();
  writer.u32(static_cast<std::uint32_t>(tables.translation.english_size));
  writer.u32(static_cast<std::uint32_t>(tables.translation.source_size));
  writer.f64s(tables.translation.values);
  writer.u32(static_cast<std::uint32_t>(tables.distortion.max_source_length));
  writer.u32(static_cast<std::uint32_t>(tables.distortion.max_english_length));
  writer.u64(tables.distortion.block_offsets.size());
  for (const long long offset : tables.distortion.block_offsets)
    writer.u64(static_cast<std::uint64_t>(offset));
  writer.f64s(tables.distortion.values);
  writer.u32(static_cast<std::uint32_t>(tables.length.max_source_length));
  writer.u32(static_cast<std::uint32_t>(tables.length.max_english_length));
  writer.f64s(tables.length.values);
  write_model_file(file, kPluginName, kModelFormatVersion, writer.bytes());
}

Ibm2Model load_model(const std::filesystem::path& file) {
  const std::string payload = read_model_file(file, kPluginName, kModelFormatVersion);
  try {
    BinaryReader reader(payload);
    ModelSettings settings;
    const std::uint32_t tokenizer = reader.u32();
    if (tokenizer > 1) throw ModelFileError("unknown tokenizer code " + std::to_string(tokenizer));
    settings.tokenizer = static_cast<TokenizerMode>(tokenizer);
    settings.level_tag = reader.u32() != 0;
    settings.shuffle_seed = reader.u32();
    settings.sampling_seed = reader.u64();
    settings.schedule.ibm1_iterations = read_dimension(&reader, "ibm1 iterations");
    settings.schedule.ibm2_iterations = read_dimension(&reader, "ibm2 iterations");
    LabelInventory inventory;
    const std::uint64_t classes = reader.u64();
    if (classes > 100'000)
      throw ModelFileError(std::to_string(classes) + " classes is implausible");
    for (std::uint64_t i = 0; i < classes; ++i) {
      const std::uint32_t level = reader.u32();
      if (level >= static_cast<std::uint32_t>(kNumLevels))
        throw ModelFileError("class level " + std::to_string(level) + " is not 0..2");
      inventory.classes.emplace_back(static_cast<Level>(level), reader.str());
    }
    std::vector<std::string> english = read_strings(&reader, payload.size());
    std::vector<std::string> source = read_strings(&reader, payload.size());
    Ibm2Tables tables;
    tables.translation.english_size = read_dimension(&reader, "english vocabulary size");
    tables.translation.source_size = read_dimension(&reader, "source vocabulary size");
    tables.translation.values = reader.f64s();
    tables.distortion.max_source_length = read_dimension(&reader, "distortion source length");
    tables.distortion.max_english_length = read_dimension(&reader, "distortion english length");
    const std::uint64_t offsets = reader.u64();
    if (offsets > payload.size()) throw ModelFileError("distortion index size is implausible");
    for (std::uint64_t i = 0; i < offsets; ++i) {
      const std::uint64_t offset = reader.u64();
      tables.distortion.block_offsets.push_back(offset == std::numeric_limits<std::uint64_t>::max()
                                                    ? -1
                                                    : static_cast<long long>(offset));
    }
    tables.distortion.values = reader.f64s();
    tables.length.max_source_length = read_dimension(&reader, "length-model source length");
    tables.length.max_english_length = read_dimension(&reader, "length-model english length");
    tables.length.values = reader.f64s();
    if (!reader.at_end()) throw ModelFileError("unexpected bytes after the payload");
    return Ibm2Model::from_parts(settings, std::move(inventory), std::move(english),
                                 std::move(source), std::move(tables));
  } catch (const ModelFileError& error) {
    throw ModelFileError(file.string() + ": bad ibm2 model: " + error.what());
  } catch (const std::invalid_argument& error) {
    throw ModelFileError(file.string() + ": inconsistent ibm2 model: " + error.what());
  }
}

}  // namespace strata::ibm2
