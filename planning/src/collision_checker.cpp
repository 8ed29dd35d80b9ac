// The only file of the planning library that includes FCL (SIM_PARAMS.md §4: a translation unit
// with FCL costs ~9 s to compile here).
#include "adaptive_bt/planning/collision_checker.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <cmath>
#include <stdexcept>

namespace adaptive_bt::planning
{
namespace
{
std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(const CollisionShape& s)
{
  switch (s.type)
  {
    case CollisionShape::Type::BOX:
      return std::make_shared<fcl::Boxd>(s.size_m.x(), s.size_m.y(), s.size_m.z());
    case CollisionShape::Type::CYLINDER:
      return std::make_shared<fcl::Cylinderd>(s.radius_m, s.length_m);
    case CollisionShape::Type::SPHERE:
      return std::make_shared<fcl::Sphered>(s.radius_m);
  }
  throw std::invalid_argument("CollisionChecker: shape '" + s.name + "' has an unknown type");
}

}  // namespace

struct CollisionChecker::Impl
{
  struct Posed
  {
    std::unique_ptr<fcl::CollisionObjectd> object;
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();  ///< in its frame (robot) or the world (scene)
    Eigen::Isometry3d now = Eigen::Isometry3d::Identity();    ///< in the arm's base frame
    double bound_m = 0.0;
    /// A box's half edges (zero for other shapes): a box is pre-tested against the other
    /// shape's bounding sphere exactly, not through its own (a wall's is a metre wide).
    Eigen::Vector3d box_half_m = Eigen::Vector3d::Zero();
    int frame = -1;
    size_t body = 0;  ///< robot: index into RobotGeometry::bodies; scene: into the scene objects
    bool posed = false;
  };
  std::vector<Posed> robot;
  std::vector<Posed> scene;
  std::vector<std::pair<size_t, size_t>> self_pairs;  ///< robot shape indices
  std::vector<Eigen::Isometry3d> frames;
  fcl::CollisionRequestd request;

  static Posed make(const CollisionShape& s, int frame, size_t body)
  {
    Posed p;
    p.object = std::make_unique<fcl::CollisionObjectd>(makeGeometry(s), fcl::Transform3d::Identity());
    p.local = s.pose;
    p.now = s.pose;
    p.bound_m = s.boundingRadiusM();
    if (s.type == CollisionShape::Type::BOX)
      p.box_half_m = s.size_m / 2;
    p.frame = frame;
    p.body = body;
    return p;
  }

  /// Whether the bounding sphere of `other` reaches `box`.
  static bool sphereReachesBox(const Posed& box, const Posed& other)
  {
    const Eigen::Vector3d c = box.now.inverse() * other.now.translation();
    const Eigen::Vector3d outside = (c.cwiseAbs() - box.box_half_m).cwiseMax(0.0);
    return outside.squaredNorm() <= other.bound_m * other.bound_m;
  }

  bool touch(Posed& a, Posed& b) const
  {
    const double reach = a.bound_m + b.bound_m;
    if ((a.now.translation() - b.now.translation()).squaredNorm() > reach * reach)
      return false;
    // The larger of two boxes, or the one box, against the other's sphere.
    const bool a_box = a.box_half_m.x() > 0.0, b_box = b.box_half_m.x() > 0.0;
    if ((a_box && (!b_box || a.bound_m >= b.bound_m)) ? !sphereReachesBox(a, b) : (b_box && !sphereReachesBox(b, a)))
      return false;
    for (Posed* p : { &a, &b })
      if (!p->posed)
      {
        p->object->setTransform(p->now);
        p->posed = true;
      }
    fcl::CollisionResultd result;
    fcl::collide(a.object.get(), b.object.get(), request, result);
    return result.isCollision();
  }
};

CollisionChecker::CollisionChecker(sim::ArmModel arm, RobotGeometry robot, std::vector<SceneObject> scene_world)
    : arm_(std::move(arm)), robot_(std::move(robot)), scene_(std::move(scene_world)), impl_(std::make_unique<Impl>())
{
  const int dof = int(arm_.dof());
  for (size_t b = 0; b < robot_.bodies.size(); ++b)
  {
    const auto& body = robot_.bodies[b];
    if (body.frame < -1 || body.frame >= dof)
      throw std::invalid_argument("CollisionChecker: body '" + body.name + "' names frame " +
                                  std::to_string(body.frame) + "; expected -1 (the arm's base) to " +
                                  std::to_string(dof - 1));
    for (const auto& s : body.shapes)
      impl_->robot.push_back(Impl::make(s, body.frame, b));
  }
  for (size_t i = 0; i < impl_->robot.size(); ++i)
    for (size_t j = i + 1; j < impl_->robot.size(); ++j)
    {
      const auto& bi = robot_.bodies[impl_->robot[i].body];
      const auto& bj = robot_.bodies[impl_->robot[j].body];
      // Shapes on one rigid body never move against each other.
      if (&bi != &bj && bi.frame != bj.frame && !robot_.pairDisabled(bi.name, bj.name))
        impl_->self_pairs.emplace_back(i, j);
    }
  for (size_t s = 0; s < scene_.size(); ++s)
    impl_->scene.push_back(Impl::make(scene_[s].shape, -1, s));
  impl_->request.num_max_contacts = 1;
  impl_->request.enable_contact = false;
  setArmBaseWorld(Eigen::Isometry3d::Identity());

  // Lever of each joint: the farthest any shape (or the tool) beyond it can be from its axis.
  const auto& joints = arm_.joints();
  double sum_sq = 0.0;
  for (int i = 0; i < dof; ++i)
  {
    double lever = 0.0;
    auto chain = [&](int frame)
    {
      double d = 0.0;
      for (int k = i + 1; k <= frame; ++k)
        d += joints[size_t(k)].origin_m.norm();
      return d;
    };
    for (const auto& p : impl_->robot)
      if (p.frame >= i)
        lever = std::max(lever, chain(p.frame) + p.local.translation().norm() + p.bound_m);
    lever = std::max(lever, chain(dof - 1) + arm_.toolOffset().norm());
    sum_sq += lever * lever;
  }
  max_point_speed_m_per_rad_ = std::sqrt(sum_sq);
}

CollisionChecker::~CollisionChecker() = default;

void CollisionChecker::setArmBaseWorld(const Eigen::Isometry3d& arm_base_world)
{
  const Eigen::Isometry3d world_to_base = arm_base_world.inverse();
  for (auto& p : impl_->scene)
  {
    p.now = world_to_base * p.local;
    p.object->setTransform(p.now);
    p.posed = true;
  }
}

long CollisionChecker::firstContact(const Eigen::VectorXd& q, const std::string& allowed_contact) const
{
  ++checks_;
  Impl& m = *impl_;
  arm_.frames(q, m.frames);
  for (auto& p : m.robot)
  {
    p.now = p.frame < 0 ? p.local : m.frames[size_t(p.frame)] * p.local;
    p.posed = false;
  }
  for (size_t k = 0; k < m.self_pairs.size(); ++k)
    if (m.touch(m.robot[m.self_pairs[k].first], m.robot[m.self_pairs[k].second]))
      return long(k);
  for (size_t r = 0; r < m.robot.size(); ++r)
  {
    const bool may_touch = robot_.bodies[m.robot[r].body].may_touch_allowed_contact;
    for (size_t s = 0; s < m.scene.size(); ++s)
    {
      if (may_touch && !allowed_contact.empty() && scene_[s].device == allowed_contact)
        continue;
      if (m.touch(m.robot[r], m.scene[s]))
        return long(m.self_pairs.size() + r * m.scene.size() + s);
    }
  }
  return -1;
}

bool CollisionChecker::collide(const Eigen::VectorXd& q, const std::string& allowed_contact) const
{
  return firstContact(q, allowed_contact) >= 0;
}

std::string CollisionChecker::describeContact(const Eigen::VectorXd& q, const std::string& allowed_contact) const
{
  const long k = firstContact(q, allowed_contact);
  if (k < 0)
    return "";
  const Impl& m = *impl_;
  auto robot_shape = [&](size_t index)
  {
    size_t count = 0;
    for (const auto& body : robot_.bodies)
    {
      if (index < count + body.shapes.size())
        return body.name + " (" + body.shapes[index - count].name + ")";
      count += body.shapes.size();
    }
    return std::string("?");
  };
  if (size_t(k) < m.self_pairs.size())
    return robot_shape(m.self_pairs[size_t(k)].first) + " touches " + robot_shape(m.self_pairs[size_t(k)].second) +
           " (self-collision)";
  const size_t rest = size_t(k) - m.self_pairs.size();
  return robot_shape(rest / m.scene.size()) + " touches " + scene_[rest % m.scene.size()].shape.name;
}

bool CollisionChecker::segmentFree(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double max_step_rad,
                                   const std::string& allowed_contact) const
{
  if (!(max_step_rad > 0.0))
    throw std::invalid_argument("CollisionChecker::segmentFree: max_step_rad must be positive");
  const int steps = std::max(1, int(std::ceil((b - a).norm() / max_step_rad)));
  for (int k = 0; k <= steps; ++k)
    if (collide(a + (b - a) * (double(k) / steps), allowed_contact))
      return false;
  return true;
}

}  // namespace adaptive_bt::planning
