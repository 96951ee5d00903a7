// Grounders by plugin name for evaluations: per-protocol settings and a thread-safe factory.
#include "strata/runtime/grounder_factory.hpp"

#include <memory>
#include <mutex>

namespace strata {

std::map<std::string, ParameterValue> protocol_parameters(const PluginInfo& info,
                                                          const std::string& protocol) {
  std::map<std::string, ParameterValue> parameters;
  const auto declares = [&info](const std::string& key) {
    for (const ParameterSpec& spec : info.schema) {
      if (spec.name == key) return true;
    }
    return false;
  };
  if (declares("tokenizer")) parameters["tokenizer"] = std::string("whitespace");
  if (info.name == "ibm2") {
    if (protocol == "cross-level") {
      parameters["scorer"] = std::string("sampled");
      parameters["level_tag"] = false;
    } else {
      parameters["scorer"] = std::string("additive");
    }
  }
  return parameters;
}

GrounderFactory make_grounder_factory(PluginLoader* loader, const std::string& name,
                                      const std::map<std::string, ParameterValue>& parameters) {
  const auto mutex = std::make_shared<std::mutex>();
  return [loader, name, parameters, mutex]() {
    const std::lock_guard<std::mutex> lock(*mutex);
    return loader->instantiate_as<Grounder>(PluginKind::kGrounder, name, parameters,
                                            PluginContext{});
  };
}

}  // namespace strata
