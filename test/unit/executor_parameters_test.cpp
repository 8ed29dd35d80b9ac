// The executor's check of its private parameter names (executor_parameters.h), without a master:
// a misspelt name fails the start naming the closest known one; a resource provider's ~NAME/
// and the names ROS code of the executor reads are allowed.
#include "executor_parameters.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

using adaptive_bt::nodelets::checkParameterNames;
using adaptive_bt::nodelets::executorParameterNames;
using adaptive_bt::nodelets::ProviderSpec;
using ::testing::HasSubstr;

TEST(ExecutorParameterNames, EveryKnownNameAndAProvidersNamespacePass)
{
  std::vector<std::string> names = executorParameterNames();
  names.push_back("device_state");  // ~device_state/device of the provider below
  names.push_back("run_task");      // ~run_task/status_frequency, actionlib's
  names.push_back("actionlib_status_frequency");
  EXPECT_EQ(checkParameterNames(names, { ProviderSpec { "device_state", "adaptive_bt/WristDeviceStateProvider" } }),
            "");
}

TEST(ExecutorParameterNames, TheDocumentedNamesIncludeTheTickThreadPriority)
{
  const auto& names = executorParameterNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "tick_thread_priority"), names.end());
}

TEST(ExecutorParameterNames, AMisspeltNameNamesTheClosestKnownOneAndTheDocs)
{
  EXPECT_EQ(checkParameterNames({ "tree", "min_tick_rate" }, {}),
            "parameter ~min_tick_rate: not a parameter of the executor (did you mean ~min_tick_rate_hz?); its "
            "parameters are listed in docs/executor.md (\"Parameters\"), and a resource provider's go under ~NAME/ of "
            "its name in ~resource_providers");
  EXPECT_THAT(checkParameterNames({ "experiance" }, {}), HasSubstr("did you mean ~experience?"));
  EXPECT_THAT(checkParameterNames({ "tre" }, {}), HasSubstr("parameter ~tre: not a parameter of the executor (did "
                                                            "you mean ~tree?)"));
}

TEST(ExecutorParameterNames, AProvidersNamespaceIsAllowedOnlyWhenTheProviderIsListed)
{
  const std::string message =
      checkParameterNames({ "tree", "device_stat" }, { ProviderSpec { "device_state", "x/Y" } });
  EXPECT_THAT(message,
              HasSubstr("parameter ~device_stat: not a parameter of the executor (did you mean ~device_state?)"));
  EXPECT_THAT(checkParameterNames({ "device_state" }, {}), HasSubstr("parameter ~device_state:"));
}

TEST(ExecutorParameterNames, NothingCloseIsSaidAndEveryUnknownNameIsListed)
{
  const std::string message = checkParameterNames({ "zzzzqqq", "tree", "wibble" }, {});
  EXPECT_THAT(message, HasSubstr("parameter ~zzzzqqq: not a parameter of the executor (no known name is close)"));
  EXPECT_THAT(message, HasSubstr("; also unknown: ~wibble"));
}
