#pragma once

// Numbers as the operator tools print them: a fixed number of decimals ("2.30"), so columns
// of a table or a screen line up.

#include <cstdio>
#include <string>

namespace adaptive_bt::tools
{
inline std::string fixedDecimals(double value, int decimals)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

}  // namespace adaptive_bt::tools
