#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace adaptive_bt
{
/// Where each of a fixed list of joints sits in another list of joint names (a reading's, or a
/// store's effort order). The lookup is redone only when the other list changes, which for a
/// joint-state stream is almost never, so asking on every tick costs a comparison of names.
/// Used by the runtime's sampling, the effort conditions and the selector.
class JointIndexMap
{
public:
  JointIndexMap() = default;
  explicit JointIndexMap(std::vector<std::string> wanted) : wanted_(std::move(wanted)) {}

  /// Replaces the joints looked for.
  void setWanted(std::vector<std::string> wanted)
  {
    wanted_ = std::move(wanted);
    valid_ = false;
  }
  const std::vector<std::string>& wanted() const { return wanted_; }

  /// For each wanted joint, its index in `names`, or -1 when `names` lacks it.
  const std::vector<int>& indicesIn(const std::vector<std::string>& names)
  {
    if (!valid_ || names != names_)
    {
      names_ = names;
      indices_.assign(wanted_.size(), -1);
      for (size_t k = 0; k < wanted_.size(); ++k)
        for (size_t i = 0; i < names.size(); ++i)
          if (names[i] == wanted_[k])
          {
            indices_[k] = int(i);
            break;
          }
      valid_ = true;
    }
    return indices_;
  }

  /// values[index], or NaN when the index is -1 or past the end of `values` (a reading whose
  /// effort vector is shorter than its names).
  static double valueAt(const std::vector<double>& values, int index)
  {
    return index >= 0 && size_t(index) < values.size() ? values[size_t(index)]
                                                       : std::numeric_limits<double>::quiet_NaN();
  }

private:
  std::vector<std::string> wanted_;
  std::vector<std::string> names_;
  std::vector<int> indices_;
  bool valid_ = false;
};

}  // namespace adaptive_bt
