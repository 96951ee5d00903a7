// An example third-party grounder: picks the goal by keywords (colours, "chair"/"block",
// "door", directions). It shows the whole plugin contract in one file: schema, lifecycle,
// train/save/load/ground, and the STRATA_PLUGIN export.
#include <algorithm>
#include <map>
#include <sstream>

#include "strata/grounder.hpp"
#include "strata/model_file.hpp"
#include "strata/text.hpp"

namespace example {

class KeywordGrounder : public strata::Grounder {
 public:
  static strata::ParameterSchema parameter_schema() {
    strata::ParameterSpec level;
    level.name = "level";
    level.type = strata::ParameterType::kString;
    level.description = "level to answer at";
    level.default_value = std::string("L2");
    level.choices = {"L1", "L2"};
    return {level};
  }

  void configure(const strata::PluginContext&, const strata::ParameterValues& parameters) override {
    level_ = *strata::parse_level(parameters.get_string("level"));
  }

  // "Training" learns which colour words occur in labels: roomIsRed -> red.
  void train(const strata::TrainingData& data, const strata::TrainOptions&) override {
    colours_.clear();
    for (const auto& [level, label] : data.inventory.classes) {
      std::istringstream in(label);
      std::string token;
      while (in >> token) {
        if (token.rfind("roomIs", 0) == 0 && token.size() > 6) {
          std::string colour = token.substr(6);
          std::transform(colour.begin(), colour.end(), colour.begin(), ::tolower);
          if (std::find(colours_.begin(), colours_.end(), colour) == colours_.end())
            colours_.push_back(colour);
        }
      }
    }
    trained_ = !colours_.empty();
  }

  bool trained() const override { return trained_; }

  void save(const std::filesystem::path& file) const override {
    strata::BinaryWriter writer;
    writer.u64(colours_.size());
    for (const std::string& colour : colours_) writer.str(colour);
    strata::write_model_file(file, "keyword", 1, writer.bytes());
  }

  void load(const std::filesystem::path& file) override {
    strata::BinaryReader reader(strata::read_model_file(file, "keyword", 1));
    colours_.clear();
    const std::uint64_t count = reader.u64();
    for (std::uint64_t i = 0; i < count && i < 1000; ++i) colours_.push_back(reader.str());
    trained_ = true;
  }

  // Reads colours against the world it is told about: a colour it knows from training but the
  // world lacks is refused with the list of rooms that do exist.
  strata::GroundingResult ground(std::string_view text, const strata::GroundingWorld& world,
                                 int k) const override {
    const std::vector<std::string> tokens =
        strata::tokenize(text, strata::TokenizerMode::kNormalized);
    const auto has = [&](const std::string& word) {
      return std::find(tokens.begin(), tokens.end(), word) != tokens.end();
    };
    const bool block = has("chair") || has("block") || has("box");
    strata::GroundingResult result;
    std::string rooms;
    for (const strata::RoomSpec& room : world.map.rooms)
      rooms += (rooms.empty() ? "" : ", ") + room.colour;
    for (const std::string& colour : colours_) {
      if (!has(colour)) continue;
      const bool exists =
          std::any_of(world.map.rooms.begin(), world.map.rooms.end(),
                      [&](const strata::RoomSpec& room) { return room.colour == colour; });
      if (!exists) {
        result.refusal = "no " + colour + " room here; rooms: " + rooms;
        return result;
      }
      std::string attribute = colour;
      attribute[0] = static_cast<char>(::toupper(attribute[0]));
      const std::string label =
          std::string(block ? "blockInRegion block0" : "agentInRegion agent0") + " roomIs" +
          attribute;
      result.hypotheses.push_back({level_, label, 0.9, {}});
    }
    if (result.hypotheses.empty()) return result;
    const double share = 0.9 / static_cast<double>(result.hypotheses.size());
    for (strata::GroundingHypothesis& hypothesis : result.hypotheses)
      hypothesis.probability = share;
    if (static_cast<int>(result.hypotheses.size()) > k)
      result.hypotheses.resize(static_cast<std::size_t>(std::max(k, 0)));
    return result;
  }

 private:
  strata::Level level_ = strata::Level::kL2;
  std::vector<std::string> colours_;
  bool trained_ = false;
};

}  // namespace example

STRATA_PLUGIN(example::KeywordGrounder, kGrounder, "keyword", "0.1.0",
              "example out-of-tree grounder: goals from colour and object keywords")
