// Bounded RTDP on small MDPs whose optimal values the test computes independently (closed form
// or value iteration), deterministic and with slips.
#include "strata_brtdp/bounded_rtdp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <deque>
#include <set>
#include <string>
#include <vector>

namespace strata::brtdp {
namespace {

constexpr double kGamma = 0.99;

// A grid maze: 4 moves, walls, one goal cell (+1 on entering it). With probability `slip` a
// move goes in one of the other three directions instead (uniformly).
class GridMdp final : public Mdp {
 public:
  GridMdp(std::vector<std::string> rows, double slip) : rows_(std::move(rows)), slip_(slip) {
    height_ = static_cast<int>(rows_.size());
    width_ = static_cast<int>(rows_.front().size());
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        if (cell(x, y) == 'S') start_ = key(x, y);
        if (cell(x, y) == 'G') goal_ = key(x, y);
      }
    }
  }
  StateKey initial_state() const override { return start_; }
  int num_actions() const override { return 4; }
  void applicable_actions(StateKey, std::vector<int>* out) const override { *out = {0, 1, 2, 3}; }
  void outcomes(StateKey state, int action, std::vector<Outcome>* out) const override {
    out->clear();
    for (int direction = 0; direction < 4; ++direction) {
      const double probability = direction == action ? 1.0 - slip_ : slip_ / 3.0;
      if (probability <= 0.0) continue;
      const StateKey next = move(state, direction);
      out->push_back(Outcome{next, probability, next == goal_ ? 1.0 : 0.0});
    }
  }
  bool is_terminal(StateKey state) const override { return state == goal_; }
  double discount() const override { return kGamma; }
  double upper_bound(StateKey state) const override {
    const int distance = std::abs(x_of(state) - x_of(goal_)) + std::abs(y_of(state) - y_of(goal_));
    return std::pow(kGamma, distance - 1);
  }

  StateKey move(StateKey state, int direction) const {
    static const int dx[] = {0, 0, 1, -1};
    static const int dy[] = {-1, 1, 0, 0};
    const int x = x_of(state) + dx[direction];
    const int y = y_of(state) + dy[direction];
    if (x < 0 || y < 0 || x >= width_ || y >= height_ || cell(x, y) == '#') return state;
    return key(x, y);
  }
  std::vector<StateKey> free_states() const {
    std::vector<StateKey> states;
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x)
        if (cell(x, y) != '#') states.push_back(key(x, y));
    return states;
  }
  // Breadth-first distance from the start to the goal (deterministic moves).
  int shortest_path_length() const {
    std::vector<int> distance(width_ * height_, -1);
    std::deque<StateKey> queue{start_};
    distance[start_] = 0;
    while (!queue.empty()) {
      const StateKey state = queue.front();
      queue.pop_front();
      if (state == goal_) return distance[state];
      for (int direction = 0; direction < 4; ++direction) {
        const StateKey next = move(state, direction);
        if (distance[next] < 0) {
          distance[next] = distance[state] + 1;
          queue.push_back(next);
        }
      }
    }
    return -1;
  }

 private:
  char cell(int x, int y) const { return rows_[y][x]; }
  StateKey key(int x, int y) const { return static_cast<StateKey>(y * width_ + x); }
  int x_of(StateKey state) const { return static_cast<int>(state) % width_; }
  int y_of(StateKey state) const { return static_cast<int>(state) / width_; }

  std::vector<std::string> rows_;
  double slip_;
  int width_ = 0;
  int height_ = 0;
  StateKey start_ = 0;
  StateKey goal_ = 0;
};

const std::vector<std::string> kMaze = {
    "S....#.....", ".###.#.###.", ".#...#...#.", ".#.#####.#.",
    ".#.......#.", ".####.####.", "......#...G",
};

// V* by value iteration over every free cell, indexed by key.
std::vector<double> optimal_values(const GridMdp& mdp) {
  std::vector<double> values(200, 0.0);
  std::vector<Outcome> outcomes;
  for (int sweep = 0; sweep < 100000; ++sweep) {
    double change = 0.0;
    for (const StateKey state : mdp.free_states()) {
      if (mdp.is_terminal(state)) continue;
      double best = -1.0;
      for (int action = 0; action < 4; ++action) {
        mdp.outcomes(state, action, &outcomes);
        double value = 0.0;
        for (const Outcome& o : outcomes)
          value += o.probability * (o.reward + kGamma * values[o.next]);
        best = std::max(best, value);
      }
      change = std::max(change, std::abs(best - values[state]));
      values[state] = best;
    }
    if (change < 1e-13) break;
  }
  return values;
}

// The value of the greedy policy, by iterative policy evaluation.
double policy_value(const GridMdp& mdp, const MdpPolicy& policy) {
  std::vector<double> values(200, 0.0);
  std::vector<int> actions(200, -1);
  for (const StateKey state : mdp.free_states()) actions[state] = policy.action(state);
  std::vector<Outcome> outcomes;
  for (int sweep = 0; sweep < 100000; ++sweep) {
    double change = 0.0;
    for (const StateKey state : mdp.free_states()) {
      if (mdp.is_terminal(state)) continue;
      mdp.outcomes(state, actions[state], &outcomes);
      double value = 0.0;
      for (const Outcome& o : outcomes)
        value += o.probability * (o.reward + kGamma * values[o.next]);
      change = std::max(change, std::abs(value - values[state]));
      values[state] = value;
    }
    if (change < 1e-13) break;
  }
  return values[mdp.initial_state()];
}

void expect_bounds_bracket(const GridMdp& mdp, const MdpPolicy& policy,
                           const std::vector<double>& optimal) {
  for (const StateKey state : mdp.free_states()) {
    EXPECT_LE(policy.lower(state), optimal[state] + 1e-9) << "state " << state;
    EXPECT_GE(policy.upper(state), optimal[state] - 1e-9) << "state " << state;
  }
}

TEST(BoundedRtdp, DeterministicMazeConvergesToTheShortestPath) {
  const GridMdp mdp(kMaze, 0.0);
  const int shortest = mdp.shortest_path_length();
  ASSERT_GT(shortest, 10);
  BoundedRtdp solver(BrtdpSettings{});
  const auto policy = solver.solve(mdp, SolveLimits{});
  EXPECT_EQ(policy->stop_reason(), StopReason::kConverged);
  const double expected = std::pow(kGamma, shortest - 1);
  EXPECT_NEAR(policy->lower(mdp.initial_state()), expected, 1e-12);
  EXPECT_NEAR(policy->upper(mdp.initial_state()), expected, 1e-4);
  // Walking the greedy policy reaches the goal in exactly the shortest number of steps.
  StateKey state = mdp.initial_state();
  int steps = 0;
  while (!mdp.is_terminal(state) && steps < 100) {
    state = mdp.move(state, policy->action(state));
    ++steps;
  }
  EXPECT_EQ(steps, shortest);
  expect_bounds_bracket(mdp, *policy, optimal_values(mdp));
}

TEST(BoundedRtdp, AdmissibleHeuristicGivesTheSameAnswerWithFewerBackups) {
  const GridMdp mdp(kMaze, 0.0);
  BoundedRtdp blind(BrtdpSettings{});
  BrtdpSettings informed_settings;
  informed_settings.use_mdp_upper_bound = true;
  BoundedRtdp informed(informed_settings);
  const auto blind_policy = blind.solve(mdp, SolveLimits{});
  const auto informed_policy = informed.solve(mdp, SolveLimits{});
  EXPECT_EQ(informed_policy->stop_reason(), StopReason::kConverged);
  EXPECT_NEAR(informed_policy->lower(mdp.initial_state()), blind_policy->lower(mdp.initial_state()),
              1e-12);
  EXPECT_LT(informed_policy->bellman_updates(), blind_policy->bellman_updates());
  // The same heuristic asked for by one solve's SolveLimits (as AMDP asks its subtask solver),
  // and only for that solve.
  SolveLimits with_heuristic;
  with_heuristic.heuristic = Heuristic::kManhattan;
  const auto overridden = blind.solve(mdp, with_heuristic);
  EXPECT_EQ(overridden->bellman_updates(), informed_policy->bellman_updates());
  EXPECT_EQ(blind.solve(mdp, SolveLimits{})->bellman_updates(), blind_policy->bellman_updates());
  SolveLimits loose;
  loose.max_diff = 0.5;
  EXPECT_LT(blind.solve(mdp, loose)->bellman_updates(), blind_policy->bellman_updates());
}

TEST(BoundedRtdp, SlipperyMazeBoundsBracketValueIterationAndPolicyIsNearOptimal) {
  const GridMdp mdp(kMaze, 0.2);
  const std::vector<double> optimal = optimal_values(mdp);
  for (const OutcomeSelection selection :
       {OutcomeSelection::kSample, OutcomeSelection::kWeightedMargin}) {
    BrtdpSettings settings;
    settings.max_diff = 1e-3;
    settings.outcome_selection = selection;
    BoundedRtdp solver(settings);
    const auto policy = solver.solve(mdp, SolveLimits{});
    SCOPED_TRACE(selection == OutcomeSelection::kSample ? "sample" : "weighted_margin");
    EXPECT_EQ(policy->stop_reason(), StopReason::kConverged);
    const StateKey start = mdp.initial_state();
    EXPECT_LE(policy->upper(start) - policy->lower(start), 1e-3);
    expect_bounds_bracket(mdp, *policy, optimal);
    // The greedy lower-bound policy is worth at least the lower bound, so within max_diff of V*.
    const double achieved = policy_value(mdp, *policy);
    EXPECT_GE(achieved, policy->lower(start) - 1e-9);
    EXPECT_GE(achieved, optimal[start] - 1e-3);
  }
}

// A chain 0..n: "forward" succeeds with probability p (else stays), "back" moves back.
class SlowChainMdp final : public Mdp {
 public:
  SlowChainMdp(int length, double p) : length_(length), p_(p) {}
  StateKey initial_state() const override { return 0; }
  int num_actions() const override { return 2; }
  void applicable_actions(StateKey, std::vector<int>* out) const override { *out = {0, 1}; }
  void outcomes(StateKey state, int action, std::vector<Outcome>* out) const override {
    out->clear();
    const auto reward = [this](StateKey next) { return next == length_ ? 1.0 : 0.0; };
    if (action == 0) {
      out->push_back(Outcome{state + 1, p_, reward(state + 1)});
      out->push_back(Outcome{state, 1.0 - p_, 0.0});
    } else {
      out->push_back(Outcome{state == 0 ? 0 : state - 1, 1.0, 0.0});
    }
  }
  bool is_terminal(StateKey state) const override { return state == length_; }
  double discount() const override { return kGamma; }

 private:
  StateKey length_;
  double p_;
};

TEST(BoundedRtdp, StochasticChainMatchesTheClosedFormValue) {
  const int length = 12;
  const double p = 0.6;
  const SlowChainMdp mdp(length, p);
  // V(d steps away) = c * r^(d-1) with c = p / (1 - (1-p) gamma), r = gamma c.
  const double c = p / (1.0 - (1.0 - p) * kGamma);
  const double expected = c * std::pow(kGamma * c, length - 1);
  BrtdpSettings settings;
  settings.max_diff = 1e-6;
  BoundedRtdp solver(settings);
  const auto policy = solver.solve(mdp, SolveLimits{});
  EXPECT_EQ(policy->stop_reason(), StopReason::kConverged);
  EXPECT_LE(policy->lower(0), expected + 1e-12);
  EXPECT_GE(policy->upper(0), expected - 1e-12);
  EXPECT_NEAR(policy->lower(0), expected, 1e-6);
  EXPECT_EQ(policy->action(0), 0);
}

TEST(BoundedRtdp, SameSeedSameResultAndLimitsAreHonoured) {
  const GridMdp mdp(kMaze, 0.2);
  BrtdpSettings settings;
  settings.max_diff = 1e-3;
  settings.seed = 42;
  BoundedRtdp first(settings);
  BoundedRtdp second(settings);
  const auto a = first.solve(mdp, SolveLimits{});
  const auto b = second.solve(mdp, SolveLimits{});
  // A second solve with the same solver repeats the first: the sampler is reseeded.
  const auto c = first.solve(mdp, SolveLimits{});
  EXPECT_EQ(a->rollouts(), b->rollouts());
  EXPECT_EQ(a->bellman_updates(), b->bellman_updates());
  EXPECT_EQ(a->rollouts(), c->rollouts());
  for (const StateKey state : mdp.free_states()) {
    EXPECT_EQ(a->lower(state), b->lower(state));
    EXPECT_EQ(a->upper(state), c->upper(state));
  }

  const auto one_rollout = first.solve(mdp, SolveLimits{0, 0, 1, {}, {}, {}});
  EXPECT_EQ(one_rollout->rollouts(), 1);
  EXPECT_EQ(one_rollout->stop_reason(), StopReason::kRolloutLimit);

  const auto small_budget = first.solve(mdp, SolveLimits{50, 0, 0, {}, {}, {}});
  EXPECT_EQ(small_budget->stop_reason(), StopReason::kBellmanLimit);
  // The budget is checked between rollouts; one rollout does at most 2 * max_depth backups.
  EXPECT_LE(small_budget->bellman_updates(), 50 + 2 * settings.max_depth);

  const auto shallow = first.solve(mdp, SolveLimits{0, 3, 100, {}, {}, {}});
  EXPECT_EQ(shallow->lower(mdp.initial_state()), 0.0)
      << "rollouts of depth 3 cannot reach a goal 20 steps away";
}

TEST(BoundedRtdp, TerminalStartNeedsNoRolloutAndDeadEndsHaveNoAction) {
  GridMdp at_goal({"SG"}, 0.0);
  struct StartAtGoal final : public Mdp {
    StateKey initial_state() const override { return 7; }
    int num_actions() const override { return 1; }
    void applicable_actions(StateKey, std::vector<int>* out) const override { out->clear(); }
    void outcomes(StateKey, int, std::vector<Outcome>* out) const override { out->clear(); }
    bool is_terminal(StateKey state) const override { return state == 7; }
    double discount() const override { return kGamma; }
  } terminal_start;
  BoundedRtdp solver(BrtdpSettings{});
  const auto policy = solver.solve(terminal_start, SolveLimits{});
  EXPECT_EQ(policy->rollouts(), 0);
  EXPECT_EQ(policy->upper(7), 0.0);

  struct DeadEnd final : public Mdp {
    StateKey initial_state() const override { return 1; }
    int num_actions() const override { return 1; }
    void applicable_actions(StateKey, std::vector<int>* out) const override { out->clear(); }
    void outcomes(StateKey, int, std::vector<Outcome>* out) const override { out->clear(); }
    bool is_terminal(StateKey) const override { return false; }
    double discount() const override { return kGamma; }
  } dead_end;
  const auto stuck = solver.solve(dead_end, SolveLimits{});
  EXPECT_EQ(stuck->stop_reason(), StopReason::kConverged);
  EXPECT_EQ(stuck->upper(1), 0.0);
  EXPECT_EQ(stuck->action(1), -1);

  const auto one_step = solver.solve(at_goal, SolveLimits{});
  EXPECT_DOUBLE_EQ(one_step->lower(at_goal.initial_state()), 1.0);
  EXPECT_EQ(at_goal.move(at_goal.initial_state(), one_step->action(at_goal.initial_state())), 1u);
}

}  // namespace
}  // namespace strata::brtdp
