#pragma once
// Private to the strategies library.

#include <cmath>
#include <string>
#include <vector>

#include "adaptive_bt/joint_index_map.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::strategies
{
/// Averages the efforts of some joints over a number of new joint-state readings (a reading
/// seen twice counts once), for an effort snapshot less noisy than one reading. Call add() once
/// per tick until it returns true; then mean() holds the average. Tick thread.
class EffortAverager
{
public:
  void start(std::vector<std::string> joints, int readings)
  {
    index_.setWanted(std::move(joints));
    wanted_readings_ = readings;
    count_ = 0;
    last_stamp_s_ = -1.0;
    sum_.assign(index_.wanted().size(), 0.0);
    problem_.clear();
  }

  /// Adds `reading` if it is new; true once enough readings were added. A joint missing from
  /// the reading, or an effort that is not a number, stops it: problem() says which.
  bool add(const JointStateReading& reading)
  {
    if (!problem_.empty() || !reading.received() || reading.stamp_s == last_stamp_s_)
      return count_ >= wanted_readings_;
    last_stamp_s_ = reading.stamp_s;
    const std::vector<int>& index = index_.indicesIn(reading.names);
    for (size_t k = 0; k < index.size(); ++k)
    {
      const double effort = JointIndexMap::valueAt(reading.effort_nm, index[k]);
      if (!std::isfinite(effort))
      {
        problem_ = "joint '" + index_.wanted()[k] + "' has no usable effort in the joint state";
        return false;
      }
      sum_[k] += effort;
    }
    ++count_;
    return count_ >= wanted_readings_;
  }

  const std::string& problem() const { return problem_; }
  double lastStampS() const { return last_stamp_s_; }
  std::vector<double> mean() const
  {
    std::vector<double> out(sum_.size(), 0.0);
    for (size_t k = 0; k < sum_.size() && count_ > 0; ++k)
      out[k] = sum_[k] / count_;
    return out;
  }

private:
  JointIndexMap index_;
  int wanted_readings_ = 1;
  int count_ = 0;
  double last_stamp_s_ = -1.0;
  std::vector<double> sum_;
  std::string problem_;
};

}  // namespace adaptive_bt::strategies
