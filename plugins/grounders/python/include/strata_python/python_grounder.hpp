#pragma once
// The `python` grounder plugin: hosts a user's Python class (train, ground, save, load) behind
// the Grounder interface, so every command works with a grounder written in Python.

#include <pybind11/pybind11.h>

#include <filesystem>
#include <memory>
#include <string>

#include "strata/grounder.hpp"

namespace strata::python_grounder {

/// The plugin's settings, read once in configure().
struct PythonGrounderConfig {
  std::string module;                ///< importable module, e.g. "my_pkg.my_grounder"
  std::string class_name;            ///< the class in it, e.g. "MyGrounder"
  std::filesystem::path search_dir;  ///< prepended to sys.path; relative to the world file
  static ParameterSchema schema();
  static PythonGrounderConfig read(const ParameterValues& values, const PluginContext& context);
};

class PythonGrounder final : public Grounder {
 public:
  PythonGrounder();
  ~PythonGrounder() override;
  static ParameterSchema parameter_schema() { return PythonGrounderConfig::schema(); }

  void configure(const PluginContext& context, const ParameterValues& parameters) override;
  void train(const TrainingData& data, const TrainOptions& options) override;
  bool trained() const override { return trained_; }
  void save(const std::filesystem::path& file) const override;
  void load(const std::filesystem::path& file) override;
  GroundingResult ground(std::string_view text, const GroundingWorld& world, int k) const override;

 private:
  /// "python grounder 'mine' (my_pkg.my_grounder.MyGrounder)", the start of every message.
  std::string who() const;

  PythonGrounderConfig config_;
  std::string instance_id_;
  std::unique_ptr<pybind11::object> instance_;  // the user's object; released with the GIL held
  bool trained_ = false;
};

}  // namespace strata::python_grounder
