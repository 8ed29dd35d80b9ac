#include "adaptive_bt/lockstep/sim_joint_state_source.h"

namespace adaptive_bt::lockstep
{
SimJointStateSource::SimJointStateSource(std::shared_ptr<const sim::Simulator> sim) : sim_(std::move(sim)) {}

const JointStateReading& SimJointStateSource::latest() const
{
  const auto& r = sim_->reading();
  if (r.stamp_s != cached_.stamp_s || cached_.names.size() != r.names.size())
  {
    cached_.stamp_s = r.stamp_s;
    cached_.names = r.names;
    cached_.position_rad.assign(r.position_rad.data(), r.position_rad.data() + r.position_rad.size());
    cached_.velocity_rad_s.assign(r.velocity_rad_s.data(), r.velocity_rad_s.data() + r.velocity_rad_s.size());
    cached_.effort_nm.assign(r.effort_nm.data(), r.effort_nm.data() + r.effort_nm.size());
  }
  return cached_;
}

}  // namespace adaptive_bt::lockstep
