// Replays every saved fuzz input (seeds and past crashes) through the fuzz target bodies.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "../fuzz/fuzz_adaptive_target.h"
#include "../fuzz/fuzz_targets.h"

namespace
{
std::vector<std::string> corpus(const std::string& name)
{
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(ABT_FUZZ_CORPUS_DIR) + "/" + name))
    if (e.is_regular_file())
      files.push_back(e.path().string());
  return files;
}

std::string read(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

TEST(FuzzCorpus, XmlLoaderInputsRunCleanly)
{
  const auto files = corpus("xml_loader_corpus");
  ASSERT_FALSE(files.empty());
  for (const auto& f : files)
  {
    SCOPED_TRACE(f);
    const std::string data = read(f);
    abt_fuzz::xmlLoaderInput(reinterpret_cast<const uint8_t*>(data.data()), data.size());
  }
}

TEST(FuzzCorpus, ScriptParserInputsRunCleanly)
{
  const auto files = corpus("script_parser_corpus");
  ASSERT_FALSE(files.empty());
  for (const auto& f : files)
  {
    SCOPED_TRACE(f);
    const std::string data = read(f);
    abt_fuzz::scriptParserInput(reinterpret_cast<const uint8_t*>(data.data()), data.size());
  }
}

TEST(FuzzCorpus, AdaptiveTaskInputsRunCleanly)
{
  const auto files = corpus("adaptive_task_corpus");
  ASSERT_FALSE(files.empty());
  for (const auto& f : files)
  {
    SCOPED_TRACE(f);
    const std::string data = read(f);
    abt_fuzz::adaptiveTaskInput(reinterpret_cast<const uint8_t*>(data.data()), data.size());
  }
}
