#pragma once

// catkin's test wrapper rebuilds ROS_PACKAGE_PATH and CMAKE_PREFIX_PATH from the devel space;
// prepend the test plugin package passed in ABT_TEST_* so pluginlib can find it.
#include <cstdlib>
#include <string>

namespace abt_test
{
inline void prependEnv(const char* var, const char* extra_var)
{
  const char* extra = std::getenv(extra_var);
  if (!extra || !*extra)
    return;
  const char* cur = std::getenv(var);
  const std::string value = std::string(extra) + (cur && *cur ? std::string(":") + cur : std::string());
  setenv(var, value.c_str(), 1);
}

inline bool setUpTestPluginEnvironment()
{
  prependEnv("ROS_PACKAGE_PATH", "ABT_TEST_ROS_PACKAGE_PATH");
  prependEnv("CMAKE_PREFIX_PATH", "ABT_TEST_CMAKE_PREFIX_PATH");
  return true;
}
}  // namespace abt_test
