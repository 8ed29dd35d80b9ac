// An integrator's ResourceProvider: adds a SimulatedForceSensor to the executor's registry
// from its ROS parameters, without adaptive_bt being recompiled.
#include <cmath>
#include <memory>
#include <pluginlib/class_list_macros.hpp>
#include <string>

#include "adaptive_bt/resource_provider.h"
#include "simulated_force_sensor.h"

namespace adaptive_bt_test_plugins
{
/// `adaptive_bt_test_plugins/SimulatedForceSensorProvider`:
/// \code
///   resource_providers: [{name: force_sensor, type: adaptive_bt_test_plugins/SimulatedForceSensorProvider}]
///   force_sensor:
///     stiffness_n_per_mm: 3.0    required: the contact's stiffness, above 0
/// \endcode
class SimulatedForceSensorProvider : public adaptive_bt::ResourceProvider
{
protected:
  void onProvide(ros::NodeHandle&, ros::NodeHandle& private_handle, adaptive_bt::ResourceRegistry& resources) override
  {
    const std::string parameter = private_handle.resolveName("stiffness_n_per_mm");
    const std::string expected = "; expected the contact's stiffness in N/mm, a number above 0";
    XmlRpc::XmlRpcValue value;
    if (!private_handle.getParam("stiffness_n_per_mm", value))
      throw adaptive_bt::RuntimeError("parameter " + parameter + " is not set" + expected);
    double stiffness_n_per_mm = 0.0;
    if (value.getType() == XmlRpc::XmlRpcValue::TypeDouble)
      stiffness_n_per_mm = static_cast<double>(value);
    else if (value.getType() == XmlRpc::XmlRpcValue::TypeInt)
      stiffness_n_per_mm = static_cast<int>(value);
    else
      throw adaptive_bt::RuntimeError("parameter " + parameter + " is not a number" + expected);
    if (!std::isfinite(stiffness_n_per_mm) || !(stiffness_n_per_mm > 0.0))
      throw adaptive_bt::RuntimeError("parameter " + parameter + " is " + std::to_string(stiffness_n_per_mm) +
                                      expected);
    resources.add<SimulatedForceSensor>(std::make_shared<SimulatedForceSensor>(stiffness_n_per_mm));
  }
};

}  // namespace adaptive_bt_test_plugins

PLUGINLIB_EXPORT_CLASS(adaptive_bt_test_plugins::SimulatedForceSensorProvider, adaptive_bt::ResourceProvider)
