// libFuzzer target: adaptive tasks (the expander, plugin parameters, the attempt loop).
#include "fuzz_adaptive_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  abt_fuzz::adaptiveTaskInput(data, size);
  return 0;
}
