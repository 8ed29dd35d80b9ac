#pragma once

// The arm configuration that holds a valve's hub head-on (the bar between the jaws), from the
// simulator's truth: what the tests hand a tree's setup as `grasp_q` (trees whose strategies
// do not grasp by themselves, i.e. have no device= parameter).
#include <string>
#include <vector>

#include "adaptive_bt/sim/simulator.h"

namespace abt_test
{
/// Simulator::headOnGraspConfiguration() as "a;b;c;d;e;f" (rad, arm order); "" when out of reach.
inline std::string valveGraspConfiguration(const adaptive_bt::sim::Simulator& sim, const std::string& valve)
{
  const std::optional<Eigen::VectorXd> q = sim.headOnGraspConfiguration(valve);
  if (!q)
    return "";
  std::string out;
  for (Eigen::Index i = 0; i < q->size(); ++i)
    out += (i ? ";" : "") + std::to_string((*q)[i]);
  return out;
}

}  // namespace abt_test
