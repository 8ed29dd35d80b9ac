#include "adaptive_bt/sim/scene.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace adaptive_bt::sim
{
namespace fs = std::filesystem;

namespace
{
/// A YAML map read with its file name for error messages, and a check that every key was known.
class Reader
{
public:
  Reader(YAML::Node node, std::string where) : node_(std::move(node)), where_(std::move(where))
  {
    if (node_.IsNull())
      node_ = YAML::Node(YAML::NodeType::Map);  // an absent section: all defaults
    if (!node_.IsMap())
      throw std::runtime_error(where_ + ": expected a map of key: value");
  }
  bool has(const std::string& key) const { return node_[key].IsDefined() && !node_[key].IsNull(); }
  template <typename T>
  T get(const std::string& key, const T& fallback)
  {
    known_.insert(key);
    if (!has(key))
      return fallback;
    try
    {
      return node_[key].as<T>();
    }
    catch (const YAML::Exception&)
    {
      throw std::runtime_error(where_ + ": '" + key + "' has the wrong type (line " +
                               std::to_string(node_[key].Mark().line + 1) + ")");
    }
  }
  double positive(const std::string& key, double fallback)
  {
    const double v = get<double>(key, fallback);
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::runtime_error(where_ + ": '" + key + "' must be a positive number");
    return v;
  }
  Eigen::Vector3d vec3(const std::string& key, const Eigen::Vector3d& fallback)
  {
    const auto v = get<std::vector<double>>(key, { fallback.x(), fallback.y(), fallback.z() });
    if (v.size() != 3)
      throw std::runtime_error(where_ + ": '" + key + "' must be a list of 3 numbers");
    return { v[0], v[1], v[2] };
  }
  YAML::Node child(const std::string& key)
  {
    known_.insert(key);
    return has(key) ? node_[key] : YAML::Node();
  }
  void checkAllKnown() const
  {
    for (const auto& kv : node_)
    {
      const std::string key = kv.first.as<std::string>();
      if (!known_.count(key))
      {
        std::string list;
        for (const auto& k : known_)
          list += (list.empty() ? "" : ", ") + k;
        throw std::runtime_error(where_ + ": unknown key '" + key + "'; expected one of: " + list);
      }
    }
  }
  const std::string& where() const { return where_; }

private:
  YAML::Node node_;
  std::string where_;
  std::set<std::string> known_;
};

YAML::Node loadFile(const std::string& path)
{
  try
  {
    YAML::Node n = YAML::LoadFile(path);
    if (!n.IsDefined() || n.IsNull())
      return YAML::Node(YAML::NodeType::Map);
    return n;
  }
  catch (const YAML::BadFile&)
  {
    throw std::runtime_error(path + ": cannot open the file");
  }
  catch (const YAML::Exception& e)
  {
    throw std::runtime_error(path + ": not valid YAML: " + e.what());
  }
}

ValveParams readValve(Reader& r, ValveParams p)
{
  p.name = r.get<std::string>("name", p.name);
  p.handle = r.get<std::string>("handle", p.handle);
  if (p.handle != "T_bar" && p.handle != "handwheel")
    throw std::runtime_error(r.where() + ": 'handle' must be T_bar or handwheel");
  p.handle_radius_m = r.positive("handle_radius_m", p.handle_radius_m);
  p.handle_width_m = r.positive("handle_width_m", p.handle_width_m);
  p.spokes = r.get<int>("spokes", p.spokes);
  if (p.spokes < 1 || p.spokes > 12)
    throw std::runtime_error(r.where() + ": 'spokes' must be 1 to 12");
  p.turns = r.positive("turns", p.turns);
  p.tau_run_nm = r.get<double>("tau_run_nm", p.tau_run_nm);
  p.k_break = r.get<double>("k_break", p.k_break);
  p.seat_contact_rad = r.positive("seat_contact_deg", p.seat_contact_rad * 180.0 / M_PI) * M_PI / 180.0;
  p.tau_tight_nm = r.positive("tau_tight_nm", p.tau_tight_nm);
  p.k_unseat = r.get<double>("k_unseat", p.k_unseat);
  p.damping_nm_s = r.get<double>("damping_nm_s", p.damping_nm_s);
  p.wall_stiffness_nm_rad = r.positive("wall_stiffness_nm_rad", p.wall_stiffness_nm_rad);
  p.stiffness_scale = r.positive("stiffness_scale", p.stiffness_scale);
  return p;
}

EStopParams readEStop(Reader& r, EStopParams p)
{
  p.name = r.get<std::string>("name", p.name);
  p.head_dia_m = r.positive("head_dia_m", p.head_dia_m);
  p.preload_n = r.get<double>("preload_n", p.preload_n);
  p.k_n_per_m = r.get<double>("k_n_per_m", p.k_n_per_m);
  p.latch_at_m = r.positive("latch_at_m", p.latch_at_m);
  p.stop_at_m = r.positive("stop_at_m", p.stop_at_m);
  p.snap_drop = r.positive("snap_drop", p.snap_drop);
  p.end_stop_stiffness_n_per_m = r.positive("end_stop_stiffness_n_per_m", p.end_stop_stiffness_n_per_m);
  p.reset_angle_rad = r.positive("reset_angle_deg", p.reset_angle_rad * 180.0 / M_PI) * M_PI / 180.0;
  p.tau_reset_nm = r.get<double>("tau_reset_nm", p.tau_reset_nm);
  p.twist_k_nm_rad = r.get<double>("twist_k_nm_rad", p.twist_k_nm_rad);
  return p;
}

GroceryParams readGrocery(Reader& r, GroceryParams p)
{
  p.name = r.get<std::string>("name", p.name);
  p.mass_kg = r.positive("mass_kg", p.mass_kg);
  p.width_m = r.positive("width_m", p.width_m);
  p.grip_force_limit_n = r.positive("grip_force_limit_n", p.grip_force_limit_n);
  p.friction_coefficient = r.positive("friction_coefficient", p.friction_coefficient);
  return p;
}

/// A [min, max] range of a camera parameter.
std::array<double, 2> range(Reader& r, const std::string& key, const std::array<double, 2>& fallback)
{
  const auto v = r.get<std::vector<double>>(key, { fallback[0], fallback[1] });
  if (v.size() != 2 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || v[0] > v[1])
    throw std::runtime_error(r.where() + ": '" + key + "' must be [min, max] with min <= max");
  return { v[0], v[1] };
}

WristCameraParams readCamera(YAML::Node node, const std::string& where)
{
  Reader r(std::move(node), where);
  WristCameraParams p;
  p.parent = r.get<std::string>("parent", p.parent);
  if (p.parent.size() != 6 || p.parent.compare(0, 5, "link0") != 0 || p.parent[5] < '0' || p.parent[5] > '6')
    throw std::runtime_error(where + ": 'parent' must be one of link00 ... link06, got '" + p.parent + "'");
  p.xyz_m = r.vec3("xyz", p.xyz_m);
  p.rpy_rad = r.vec3("rpy", p.rpy_rad);
  p.width_px = r.get<int>("width", p.width_px);
  p.height_px = r.get<int>("height", p.height_px);
  if (p.width_px < 16 || p.height_px < 16 || p.width_px > 8192 || p.height_px > 8192)
    throw std::runtime_error(where + ": 'width' and 'height' must be 16 to 8192 pixels");
  p.h_fov_rad = r.positive("h_fov_deg", p.h_fov_rad * 180.0 / M_PI) * M_PI / 180.0;
  p.v_fov_rad = r.positive("v_fov_deg", p.v_fov_rad * 180.0 / M_PI) * M_PI / 180.0;
  if (p.h_fov_rad >= M_PI || p.v_fov_rad >= M_PI)
    throw std::runtime_error(where + ": 'h_fov_deg' and 'v_fov_deg' must be below 180");
  p.rate_hz = r.positive("rate_hz", p.rate_hz);
  p.processing_s = r.get<double>("processing_s", p.processing_s);
  if (!(p.processing_s >= 0.0))
    throw std::runtime_error(where + ": 'processing_s' must not be negative");
  p.min_range_m = r.positive("min_range_m", p.min_range_m);
  p.noise_sigma_grey = range(r, "noise_sigma_grey", p.noise_sigma_grey);
  p.blur_sigma_px = range(r, "blur_sigma_px", p.blur_sigma_px);
  p.gain = range(r, "gain", p.gain);
  p.offset_grey = range(r, "offset_grey", p.offset_grey);
  p.gradient = range(r, "gradient", p.gradient);
  if (p.noise_sigma_grey[0] < 0.0 || p.blur_sigma_px[0] < 0.0 || !(p.gain[0] > 0.0) || p.gradient[0] < 0.0)
    throw std::runtime_error(where + ": noise, blur and gradient must not be negative, the gain must be positive");
  r.checkAllKnown();
  return p;
}

/// `position` and `rpy` (fixed axes x, then y, then z) of a scene entry.
Eigen::Isometry3d readPositionRpy(Reader& r)
{
  const Eigen::Vector3d rpy = r.vec3("rpy", Eigen::Vector3d::Zero());
  return Eigen::Translation3d(r.vec3("position", Eigen::Vector3d::Zero())) *
         Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
}

/// One fixed solid of `obstacles:` (obstacle_spec.h).
ObstacleSpec readObstacle(Reader& r)
{
  ObstacleSpec o;
  o.name = r.get<std::string>("name", "");
  if (o.name.empty())
    throw std::runtime_error(r.where() + ": 'name' is missing (each obstacle needs a name for error messages)");
  const std::string shape = r.get<std::string>("shape", "");
  if (shape == "box")
  {
    o.shape = ObstacleSpec::Shape::BOX;
    o.size_m = r.vec3("size_m", o.size_m);
    if (!(o.size_m.minCoeff() > 0.0))
      throw std::runtime_error(r.where() + ": 'size_m' of a box must be 3 positive edge lengths");
  }
  else if (shape == "cylinder")
  {
    o.shape = ObstacleSpec::Shape::CYLINDER;
    o.radius_m = r.positive("radius_m", 0.0);
    o.length_m = r.positive("length_m", 0.0);
  }
  else if (shape == "sphere")
  {
    o.shape = ObstacleSpec::Shape::SPHERE;
    o.radius_m = r.positive("radius_m", 0.0);
  }
  else
    throw std::runtime_error(r.where() + ": 'shape' must be box, cylinder or sphere, not '" + shape + "'");
  o.pose_world = readPositionRpy(r);
  return o;
}

/// A device or object file on its own: read with the defaults, every key checked.
template <typename Params, typename ReadFn>
Params loadParamsFile(const std::string& path, ReadFn read)
{
  Reader r(loadFile(path), path);
  Params p = read(r, Params());
  r.checkAllKnown();
  return p;
}

/// A scene entry: its `file` (relative to the scene) if any, then the entry's own keys on top.
template <typename Params, typename ReadFn>
Params fromFileWithOverrides(Reader& entry, const fs::path& dir, ReadFn read)
{
  Params base;
  if (entry.has("file"))
    base = loadParamsFile<Params>((dir / entry.get<std::string>("file", "")).lexically_normal().string(), read);
  return read(entry, base);
}

}  // namespace

ValveParams loadValveParams(const std::string& path)
{
  return loadParamsFile<ValveParams>(path, readValve);
}
EStopParams loadEStopParams(const std::string& path)
{
  return loadParamsFile<EStopParams>(path, readEStop);
}
GroceryParams loadGroceryParams(const std::string& path)
{
  return loadParamsFile<GroceryParams>(path, readGrocery);
}

SceneConfig loadScene(const std::string& path)
{
  const fs::path dir = fs::path(path).parent_path();
  Reader root(loadFile(path), path);
  SceneConfig c;
  c.dt_s = root.positive("dt_s", c.dt_s);
  c.seed = root.get<uint64_t>("seed", c.seed);
  c.servo_gain_per_s = root.positive("servo_gain_per_s", c.servo_gain_per_s);
  c.grasp_tolerance_m = root.positive("grasp_tolerance_m", c.grasp_tolerance_m);
  c.grasp_alignment_tolerance_rad = root.positive("grasp_alignment_tolerance_rad", c.grasp_alignment_tolerance_rad);
  {
    Reader b(root.child("base"), path + ": base");
    const auto pose = b.get<std::vector<double>>("pose", { 0, 0, 0, 0 });
    if (pose.size() != 4)
      throw std::runtime_error(path + ": base: 'pose' must be [x, y, z, yaw]");
    c.base_pose =
        Eigen::Translation3d(pose[0], pose[1], pose[2]) * Eigen::AngleAxisd(pose[3], Eigen::Vector3d::UnitZ());
    c.base.linear_compliance_m_per_n = b.get<double>("linear_compliance_m_per_n", c.base.linear_compliance_m_per_n);
    c.base.angular_compliance_rad_per_nm =
        b.get<double>("angular_compliance_rad_per_nm", c.base.angular_compliance_rad_per_nm);
    c.base.walk_speed_m_s = b.positive("walk_speed_m_s", c.base.walk_speed_m_s);
    c.base.turn_rate_rad_s = b.positive("turn_rate_rad_s", c.base.turn_rate_rad_s);
    c.base.arm_mount_m = b.vec3("arm_mount_m", c.base.arm_mount_m);
    b.checkAllKnown();
  }
  {
    Reader a(root.child("arm"), path + ": arm");
    const auto q = a.get<std::vector<double>>("q_initial", {});
    if (!q.empty())
    {
      if (q.size() != c.arm.dof())
        throw std::runtime_error(path + ": arm: 'q_initial' must have " + std::to_string(c.arm.dof()) + " entries");
      c.q_initial = Eigen::Map<const Eigen::VectorXd>(q.data(), Eigen::Index(q.size()));
    }
    a.checkAllKnown();
  }
  {
    Reader s(root.child("sensors"), path + ": sensors");
    c.sensors.effort_noise_nm = s.get<double>("effort_noise_nm", c.sensors.effort_noise_nm);
    c.sensors.position_noise_rad = s.get<double>("position_noise_rad", c.sensors.position_noise_rad);
    c.sensors.grasp_offset_m = s.get<double>("grasp_offset_m", c.sensors.grasp_offset_m);
    s.checkAllKnown();
  }
  c.camera = readCamera(root.child("camera"), path + ": camera");
  auto list = [&](const std::string& key)
  {
    YAML::Node n = root.child(key);
    if (!n.IsDefined() || n.IsNull())
      return YAML::Node(YAML::NodeType::Sequence);
    if (!n.IsSequence())
      throw std::runtime_error(path + ": '" + key + "' must be a list");
    return n;
  };
  int i = 0;
  for (const auto& v : list("valves"))
  {
    Reader r(v, path + ": valves[" + std::to_string(i++) + "]");
    r.get<std::string>("file", "");
    ValveSpec spec;
    spec.hub_world = r.vec3("hub", spec.hub_world);
    spec.axis_world = r.vec3("axis", spec.axis_world);
    spec.rotation_from_closed_rad = r.get<double>("rotation_from_closed_rad", spec.rotation_from_closed_rad);
    spec.rotation_known = r.get<bool>("rotation_known", spec.rotation_known);
    spec.params = fromFileWithOverrides<ValveParams>(r, dir, readValve);
    r.checkAllKnown();
    if (spec.axis_world.norm() < 1e-9)
      throw std::runtime_error(r.where() + ": 'axis' must not be zero");
    c.valves.push_back(spec);
  }
  i = 0;
  for (const auto& e : list("estops"))
  {
    Reader r(e, path + ": estops[" + std::to_string(i++) + "]");
    r.get<std::string>("file", "");
    EStopSpec spec;
    spec.cap_world = r.vec3("cap", spec.cap_world);
    spec.axis_out_world = r.vec3("axis_out", spec.axis_out_world);
    spec.latched = r.get<bool>("latched", false);
    spec.params = fromFileWithOverrides<EStopParams>(r, dir, readEStop);
    r.checkAllKnown();
    c.estops.push_back(spec);
  }
  i = 0;
  for (const auto& it : list("items"))
  {
    Reader r(it, path + ": items[" + std::to_string(i++) + "]");
    r.get<std::string>("file", "");
    ItemSpec spec;
    spec.pose_world =
        Eigen::Translation3d(r.vec3("position", Eigen::Vector3d::Zero())) * Eigen::Quaterniond::Identity();
    spec.on_support = r.get<bool>("on_support", spec.on_support);
    spec.params = fromFileWithOverrides<GroceryParams>(r, dir, readGrocery);
    r.checkAllKnown();
    c.items.push_back(spec);
  }
  i = 0;
  for (const auto& t : list("tags"))
  {
    Reader r(t, path + ": tags[" + std::to_string(i++) + "]");
    AprilTagSpec tag;
    tag.id = r.get<int>("id", -1);
    if (tag.id < 0 || tag.id > 586)
      throw std::runtime_error(r.where() + ": 'id' must be a tag36h11 id, 0 to 586");
    tag.size_m = r.positive("size_m", tag.size_m);
    tag.pose_world = readPositionRpy(r);
    tag.attached_to = r.get<std::string>("attached_to", "");
    r.checkAllKnown();
    c.tags.push_back(tag);
  }
  {
    YAML::Node b = root.child("basket");
    if (b.IsDefined() && !b.IsNull())
    {
      Reader r(b, path + ": basket");
      c.basket.present = true;
      c.basket.position_world = r.vec3("position", c.basket.position_world);
      c.basket.size_m = r.vec3("size_m", c.basket.size_m);
      r.checkAllKnown();
    }
  }
  i = 0;
  for (const auto& o : list("obstacles"))
  {
    Reader r(o, path + ": obstacles[" + std::to_string(i++) + "]");
    c.obstacles.push_back(readObstacle(r));
    r.checkAllKnown();
  }
  i = 0;
  for (const auto& f : list("faults"))
  {
    Reader r(f, path + ": faults[" + std::to_string(i++) + "]");
    Fault fault;
    try
    {
      fault.type = faultTypeFromString(r.get<std::string>("type", ""));
    }
    catch (const std::invalid_argument& e)
    {
      throw std::runtime_error(r.where() + ": " + e.what());
    }
    fault.start_s = r.get<double>("start_s", 0.0);
    fault.duration_s = r.get<double>("duration_s", 0.0);
    fault.joint = r.get<int>("joint", -1);
    fault.magnitude = r.get<double>("magnitude_nm", 0.0);
    const auto w = r.get<std::vector<double>>("wrench", { 0, 0, 0, 0, 0, 0 });
    if (w.size() != 6)
      throw std::runtime_error(r.where() + ": 'wrench' must be [fx, fy, fz, mx, my, mz]");
    fault.wrench = Eigen::Map<const Vector6d>(w.data());
    r.checkAllKnown();
    c.faults.push_back(fault);
  }
  root.checkAllKnown();
  return c;
}

}  // namespace adaptive_bt::sim
