#include "adaptive_bt/planning/scene_geometry.h"

#include <cmath>

namespace adaptive_bt::planning
{
namespace
{
// The authors' device models (SIM_PARAMS.md §2.1).
constexpr double kTBarRadiusM = 0.0063;
constexpr double kHandwheelThicknessM = 0.019;
constexpr double kEStopCapLengthM = 0.014;
constexpr double kEStopShaftRadiusM = 0.014;
constexpr double kEStopShaftLengthM = 0.011;
// The basket's walls and floor [EST].
constexpr double kBasketWallM = 0.005;

/// A pose at `centre` whose z axis points along `axis`.
Eigen::Isometry3d alongAxis(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis)
{
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(centre);
  t.rotate(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized()));
  return t;
}

Eigen::Isometry3d translation(const Eigen::Vector3d& p)
{
  return Eigen::Isometry3d(Eigen::Translation3d(p));
}

CollisionShape fromObstacle(const sim::ObstacleSpec& o)
{
  switch (o.shape)
  {
    case sim::ObstacleSpec::Shape::BOX:
      return CollisionShape::box(o.name, o.size_m, o.pose_world);
    case sim::ObstacleSpec::Shape::CYLINDER:
      return CollisionShape::cylinder(o.name, o.radius_m, o.length_m, o.pose_world);
    case sim::ObstacleSpec::Shape::SPHERE:
      return CollisionShape::sphere(o.name, o.radius_m, o.pose_world);
  }
  return {};
}

}  // namespace

std::vector<SceneObject> sceneObjects(const sim::SceneConfig& scene)
{
  std::vector<SceneObject> out;
  for (const auto& v : scene.valves)
  {
    const std::string& name = v.params.name;
    if (v.params.handle == "handwheel")
      out.push_back({ CollisionShape::cylinder(name + "_handwheel", v.params.handle_radius_m, kHandwheelThicknessM,
                                               alongAxis(v.hub_world, v.axis_world)),
                      name });
    else
      out.push_back({ CollisionShape::cylinder(name + "_t_bar", std::hypot(v.params.handle_radius_m, kTBarRadiusM),
                                               2 * kTBarRadiusM, alongAxis(v.hub_world, v.axis_world)),
                      name });
  }
  for (const auto& e : scene.estops)
  {
    const std::string& name = e.params.name;
    const Eigen::Vector3d out_dir = e.axis_out_world.normalized();
    out.push_back({ CollisionShape::cylinder(name + "_cap", e.params.head_dia_m / 2, kEStopCapLengthM,
                                             alongAxis(e.cap_world - out_dir * (kEStopCapLengthM / 2), out_dir)),
                    name });
    out.push_back({ CollisionShape::cylinder(
                        name + "_shaft", kEStopShaftRadiusM, kEStopShaftLengthM,
                        alongAxis(e.cap_world - out_dir * (kEStopCapLengthM + kEStopShaftLengthM / 2), out_dir)),
                    name });
  }
  for (const auto& item : scene.items)
    out.push_back(
        { CollisionShape::sphere(item.params.name, item.params.width_m / 2, item.pose_world), item.params.name });
  if (scene.basket.present)
  {
    const Eigen::Vector3d& c = scene.basket.position_world;
    const Eigen::Vector3d& s = scene.basket.size_m;
    const double w = kBasketWallM;
    out.push_back({ CollisionShape::box("basket_floor", { s.x() + 2 * w, s.y() + 2 * w, w },
                                        translation(c - Eigen::Vector3d(0, 0, w / 2))),
                    "" });
    for (int side : { -1, 1 })
    {
      out.push_back({ CollisionShape::box("basket_wall_x", { w, s.y() + 2 * w, s.z() },
                                          translation(c + Eigen::Vector3d(side * (s.x() + w) / 2, 0, s.z() / 2))),
                      "" });
      out.push_back({ CollisionShape::box("basket_wall_y", { s.x(), w, s.z() },
                                          translation(c + Eigen::Vector3d(0, side * (s.y() + w) / 2, s.z() / 2))),
                      "" });
    }
  }
  for (const auto& o : scene.obstacles)
    out.push_back({ fromObstacle(o), "" });
  return out;
}

}  // namespace adaptive_bt::planning
