// Values shared by the module's bindings: JSON and states as Python objects, the plugin folder.
#include <dlfcn.h>

#include "bindings.hpp"

namespace strata::python {

namespace py = pybind11;
using namespace pybind11::literals;

py::object to_python(const nlohmann::json& json) {
  switch (json.type()) {
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, value] : json.items()) dict[py::str(key)] = to_python(value);
      return dict;
    }
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const nlohmann::json& value : json) list.append(to_python(value));
      return list;
    }
    case nlohmann::json::value_t::string:
      // User text may not be UTF-8: decode with U+FFFD, as `--json` prints it.
      return py::reinterpret_steal<py::object>(PyUnicode_DecodeUTF8(
          json.get_ref<const std::string&>().data(),
          static_cast<Py_ssize_t>(json.get_ref<const std::string&>().size()), "replace"));
    case nlohmann::json::value_t::boolean: return py::bool_(json.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(json.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(json.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(json.get<double>());
    default: return py::none();
  }
}

py::dict state_to_python(const WorldMap& map, const WorldState& state) {
  py::list blocks;
  for (std::size_t index = 0; index < state.blocks.size(); ++index) {
    blocks.append(py::dict("name"_a = index < map.blocks.size() ? map.blocks[index].name : "",
                           "x"_a = state.blocks[index].x, "y"_a = state.blocks[index].y));
  }
  return py::dict("agent"_a = py::dict("x"_a = state.agent.x, "y"_a = state.agent.y,
                                       "facing"_a = to_string(state.agent.facing)),
                  "blocks"_a = blocks, "text"_a = to_string(state));
}

std::filesystem::path module_plugin_dir() {
  Dl_info self{};
  if (::dladdr(reinterpret_cast<void*>(&module_plugin_dir), &self) == 0 ||
      self.dli_fname == nullptr)
    return {};
  const std::filesystem::path module_dir = std::filesystem::path(self.dli_fname).parent_path();
  const std::filesystem::path installed =
      (module_dir / STRATA_PYTHON_INSTALLED_PLUGIN_DIR).lexically_normal();
  if (std::filesystem::is_directory(installed)) return installed;
  const std::filesystem::path build_tree = STRATA_PYTHON_BUILD_PLUGIN_DIR;
  if (std::filesystem::is_directory(build_tree)) return build_tree;
  return {};
}

}  // namespace strata::python
