#pragma once
// One feasibility rule for every point of every family: played episodes of policies and agents,
// offline solutions replayed in the environment, planned trajectories played open loop.
//   A point is feasible when the flight region (C1-C3), the speed limits, C4 and C5 hold in every
//   slot ("hard" constraints, which the UAV controls), and the share of slots in which C6 or C7
//   is violated is at most α (`radio.chance_violation_share`, default 0.05).
// An online policy cannot know a slot's fading before it acts (the draws follow its action), so
// C6/C7 can hold only with a probability; α is the chance level of the greedy policy's bound. A
// clairvoyant solution may meet them in every slot, and is judged by the same rule.
// Over several episodes of one policy the slots are pooled.
#include <cstddef>
#include <span>
#include <string>

#include "ssmc/episode.hpp"
#include "ssmc/scenario.hpp"

namespace ssmc {

// Slot counts of one or more episodes.
struct ConstraintCounts {
  std::size_t slots = 0;
  std::size_t hard_violation_slots = 0;    // region left (k[t] = 0), C5 exceeded, or not flown
  std::size_t chance_violation_slots = 0;  // C6 or C7 violated (at any vessel)
  ConstraintCounts& operator+=(const ConstraintCounts& other);
};

struct Feasibility {
  bool feasible = false;
  double violation_share = 0.0;  // chance_violation_slots / slots
  ConstraintCounts counts;
  // Empty when feasible; else which part of the rule failed, in words.
  std::string reason;
};

// Throws std::invalid_argument for α outside [0, 1] or no slots.
Feasibility judge_feasibility(const ConstraintCounts& counts, double alpha);

ConstraintCounts constraint_counts(const EpisodeResult& episode);
Feasibility episode_feasibility(const EpisodeResult& episode, const Scenario& scenario);
Feasibility episodes_feasibility(std::span<const EpisodeResult> episodes, const Scenario& scenario);

}  // namespace ssmc
