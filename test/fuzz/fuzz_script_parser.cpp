// libFuzzer target: the script parser and evaluator.
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  abt_fuzz::scriptParserInput(data, size);
  return 0;
}
