#pragma once

// The arm configuration that holds a valve's hub head-on, from the simulator's model: what the
// tests hand a tree's setup as `grasp_q` until strategies approach devices by themselves.
#include <string>
#include <vector>

#include "adaptive_bt/sim/simulator.h"

namespace abt_test
{
/// Joint positions (rad, arm order) putting the tool at `valve`'s hub, by inverse kinematics
/// from the arm's current configuration, as "a;b;c;d;e;f"; "" when the IK does not converge.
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
