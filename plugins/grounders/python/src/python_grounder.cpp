// The `python` grounder plugin: every call takes the GIL, converts the SDK's values to plain
// Python objects, calls the user's method and turns its exceptions into messages with file:line.
#include "strata_python/python_grounder.hpp"

#include <stdexcept>
#include <system_error>

#include "strata/model_file.hpp"
#include "strata_python/python_interpreter.hpp"
#include "strata_python/python_values.hpp"

namespace strata::python_grounder {

namespace py = pybind11;
namespace fs = std::filesystem;

ParameterSchema PythonGrounderConfig::schema() {
  return {
      ParameterSpec::required("module", ParameterType::kString,
                              "the Python module holding the grounder class, e.g. "
                              "my_pkg.my_grounder"),
      ParameterSpec::required("class", ParameterType::kString,
                              "the class: train(examples, options), ground(text, world, k), "
                              "save(path), load(path)"),
      ParameterSpec::text("path", "folder put first on sys.path (relative to the world file)", "")};
}

PythonGrounderConfig PythonGrounderConfig::read(const ParameterValues& values,
                                                const PluginContext& context) {
  PythonGrounderConfig config;
  config.module = values.get_string("module");
  config.class_name = values.get_string("class");
  const fs::path path = values.get_string("path");
  if (!path.empty()) {
    config.search_dir =
        path.is_relative() && !context.config_dir.empty() ? context.config_dir / path : path;
    if (!fs::is_directory(config.search_dir))
      throw std::runtime_error("path: '" + config.search_dir.string() + "' is not a folder");
  }
  return config;
}

PythonGrounder::PythonGrounder() = default;

PythonGrounder::~PythonGrounder() {
  if (instance_) {
    const GilLock lock;
    instance_.reset();
  }
}

std::string PythonGrounder::who() const {
  const std::string id = instance_id_.empty() ? "" : " '" + instance_id_ + "'";
  return "python grounder" + id + " (" + config_.module + "." + config_.class_name + ")";
}

void PythonGrounder::configure(const PluginContext& context, const ParameterValues& parameters) {
  config_ = PythonGrounderConfig::read(parameters, context);
  instance_id_ = context.instance_id;
  ensure_interpreter();
  const GilLock lock;
  try {
    if (!config_.search_dir.empty()) {
      py::list sys_path = py::module_::import("sys").attr("path");
      const py::str folder(fs::absolute(config_.search_dir).lexically_normal().string());
      if (!sys_path.contains(folder)) sys_path.insert(0, folder);
    }
    const py::module_ module = py::module_::import(config_.module.c_str());
    if (!py::hasattr(module, config_.class_name.c_str()))
      throw std::runtime_error(who() + ": module '" + config_.module + "' (" +
                               py::str(module.attr("__file__")).cast<std::string>() +
                               ") has no class '" + config_.class_name + "'");
    const py::object grounder_class = module.attr(config_.class_name.c_str());
    py::object instance = grounder_class();
    for (const char* method : {"train", "ground", "save", "load"}) {
      if (!py::hasattr(instance, method))
        throw std::runtime_error(who() + ": the class has no method " + method +
                                 "() (a grounder implements train, ground, save and load)");
    }
    instance_ = std::make_unique<py::object>(std::move(instance));
  } catch (const py::error_already_set& error) {
    throw std::runtime_error(who() + ": loading the class failed: " + describe_python_error(error));
  }
}

void PythonGrounder::train(const TrainingData& data, const TrainOptions& options) {
  const GilLock lock;
  try {
    instance_->attr("train")(examples_to_python(data), train_options_to_python(data, options));
  } catch (const py::error_already_set& error) {
    throw std::runtime_error(who() + ": train() raised " + describe_python_error(error));
  }
  trained_ = true;
}

void PythonGrounder::save(const fs::path& file) const {
  // The user writes a temporary file and it replaces the model file whole, as the SDK promises.
  const fs::path temporary = file.string() + ".partial";
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  {
    const GilLock lock;
    try {
      instance_->attr("save")(temporary.string());
    } catch (const py::error_already_set& error) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw std::runtime_error(who() + ": save('" + file.string() + "') raised " +
                               describe_python_error(error));
    }
  }
  if (!fs::exists(temporary))
    throw std::runtime_error(who() + ": save('" + file.string() + "') wrote no file");
  fs::rename(temporary, file);
}

void PythonGrounder::load(const fs::path& file) {
  if (!fs::exists(file)) throw ModelFileError(file.string() + ": no such model file");
  const GilLock lock;
  try {
    instance_->attr("load")(file.string());
  } catch (const py::error_already_set& error) {
    throw ModelFileError(file.string() + ": " + who() + ": load() raised " +
                         describe_python_error(error));
  }
  trained_ = true;
}

GroundingResult PythonGrounder::ground(std::string_view text, const GroundingWorld& world,
                                       int k) const {
  const GilLock lock;
  try {
    // Text that is not UTF-8 reaches Python with U+FFFD in place of the bad bytes.
    const auto python_text = py::reinterpret_steal<py::str>(
        PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "replace"));
    if (!python_text) throw py::error_already_set();
    const py::object returned = instance_->attr("ground")(python_text, world_to_python(world), k);
    return grounding_from_python(returned, world, k, who());
  } catch (const py::error_already_set& error) {
    throw std::runtime_error(who() + ": ground() raised " + describe_python_error(error));
  }
}

}  // namespace strata::python_grounder

STRATA_PLUGIN(strata::python_grounder::PythonGrounder, kGrounder, "python", "0.1.0",
              "hosts a grounder written in Python: a class with train, ground, save and load")
