// Out-of-line key functions: one vtable and typeinfo per interface, in the SDK library, so
// dynamic_cast works across plugin libraries loaded with RTLD_LOCAL.
#include <stdexcept>

#include "strata/body.hpp"
#include "strata/bridge.hpp"
#include "strata/grounder.hpp"
#include "strata/hierarchy.hpp"
#include "strata/mdp.hpp"
#include "strata/planner.hpp"
#include "strata/plugin.hpp"

namespace strata {

Plugin::~Plugin() = default;
void Plugin::activate() {}
void Plugin::deactivate() {}
void Plugin::cleanup() {}

Mdp::~Mdp() = default;
double Mdp::upper_bound(StateKey) const {
  return 1.0;
}
double Mdp::lower_bound(StateKey) const {
  return 0.0;
}
std::string Mdp::action_name(int action) const {
  return "a" + std::to_string(action);
}
std::string Mdp::state_name(StateKey state) const {
  return "s" + std::to_string(state);
}

LevelMdp::~LevelMdp() = default;
TaskHierarchy::~TaskHierarchy() = default;
std::unique_ptr<LevelMdp> TaskHierarchy::make_subtask_mdp(Level level, const Goal& goal,
                                                          const WorldState& start,
                                                          Heuristic heuristic) const {
  return make_mdp(level, goal, start, heuristic);
}

MdpPolicy::~MdpPolicy() = default;
MdpSolver::~MdpSolver() = default;
Planner::~Planner() = default;
MdpSolver* Planner::mdp_solver() {
  return nullptr;
}

Grounder::~Grounder() = default;

Body::~Body() = default;
std::map<std::string, double> Body::telemetry() const {
  return {};
}
void Body::set_observer(std::function<void(const BodySample&)>) {}
bool Body::start_recording(const std::filesystem::path&, std::string* error) {
  if (error != nullptr) *error = "this body cannot record video";
  return false;
}
void Body::stop_recording() {}

Bridge::~Bridge() = default;

}  // namespace strata
