#pragma once
/// @file
/// The generic MDP that flat planners (BRTDP) solve. States are opaque 64-bit keys.

#include <cstdint>
#include <string>
#include <vector>

#include "strata/export.hpp"

namespace strata {

using StateKey = std::uint64_t;

/// One possible result of taking an action.
struct Outcome {
  StateKey next = 0;
  double probability = 1.0;
  double reward = 0.0;
};

/// A discounted MDP with enumerable actions and outcomes. Implementations must be
/// safe to call concurrently from const methods.
class STRATA_EXPORT Mdp {
 public:
  virtual ~Mdp();
  virtual StateKey initial_state() const = 0;
  /// Number of action indices [0, n); not every action need be applicable everywhere.
  virtual int num_actions() const = 0;
  /// Appends the applicable action indices in `state` to `out` (cleared first).
  virtual void applicable_actions(StateKey state, std::vector<int>* out) const = 0;
  /// Appends the outcomes of `action` in `state` to `out` (cleared first). Probabilities sum to 1.
  virtual void outcomes(StateKey state, int action, std::vector<Outcome>* out) const = 0;
  /// Goal (or otherwise absorbing) states: value 0 from here on.
  virtual bool is_terminal(StateKey state) const = 0;
  virtual double discount() const = 0;
  /// An admissible upper bound on V*(state); planners may use it to initialise bounds.
  virtual double upper_bound(StateKey state) const;
  /// A lower bound on V*(state).
  virtual double lower_bound(StateKey state) const;
  virtual std::string action_name(int action) const;
  virtual std::string state_name(StateKey state) const;
};

}  // namespace strata
