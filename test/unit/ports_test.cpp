// Ports: typed getInput/setOutput, defaults, string conversion, vectors, enums, custom types.
#include <gtest/gtest.h>

#include "trace_helpers.h"

using namespace abt_test;

namespace
{
struct Point2
{
  double x = 0, y = 0;
};

enum class Mode
{
  SLOW = 1,
  FAST = 5
};

struct Captured
{
  int i = 0;
  double d = 0;
  bool b = false;
  std::string s;
  std::vector<double> v;
  std::vector<std::string> names;
  Point2 p;
  Mode mode = Mode::SLOW;
  std::string missing_error;
};

class PortsProbe : public SyncActionNode
{
public:
  PortsProbe(const std::string& name, const NodeConfig& config, Captured* c) : SyncActionNode(name, config), c_(c) {}
  static PortsList providedPorts()
  {
    return { InputPort<int>("i", 11, "an int"),
             InputPort<double>("d"),
             InputPort<bool>("b"),
             InputPort<std::string>("s"),
             InputPort<std::vector<double>>("v"),
             InputPort<std::vector<std::string>>("names"),
             InputPort<Point2>("p"),
             InputPort<Mode>("mode"),
             InputPort<int>("never_set"),
             OutputPort<double>("out"),
             OutputPort<int>("out_default", "{default_out}", "") };
  }

protected:
  NodeStatus tick() override
  {
    c_->i = getInput<int>("i").value();
    c_->d = getInput<double>("d").value();
    c_->b = getInput<bool>("b").value();
    c_->s = getInput<std::string>("s").value();
    c_->v = getInput<std::vector<double>>("v").value();
    c_->names = getInput<std::vector<std::string>>("names").value();
    c_->p = getInput<Point2>("p").value();
    c_->mode = getInput<Mode>("mode").value();
    c_->missing_error = getInput<int>("never_set").error();
    if (!setOutput("out", c_->d * 2))
      return NodeStatus::FAILURE;
    if (!setOutput("out_default", 9))
      return NodeStatus::FAILURE;
    return NodeStatus::SUCCESS;
  }

private:
  Captured* c_;
};
}  // namespace

namespace adaptive_bt
{
template <>
Point2 convertFromString<Point2>(StringView text)
{
  const auto parts = splitString(text, ',');
  if (parts.size() != 2)
    throw RuntimeError("expected 'x,y'");
  return Point2 { convertFromString<double>(parts[0]), convertFromString<double>(parts[1]) };
}
}  // namespace adaptive_bt

TEST(Ports, LiteralsBlackboardDefaultsAndOutputs)
{
  NodeFactory f;
  Captured c;
  f.registerScriptingEnum("FAST", int(Mode::FAST));
  f.registerBuilder(makeManifest<PortsProbe>("Probe"), [&c](const std::string& n, const NodeConfig& cfg)
                    { return std::make_unique<PortsProbe>(n, cfg, &c); });
  Tree t = f.createTreeFromText(wrapMain(R"(<Sequence>
      <Script code="dd := 2.5; txt := 'from bb'"/>
      <Probe d="{dd}" b="true" s="{txt}" v="1;2.5;-3" names="a;b;c" p="1.5,-2" mode="FAST" out="{result}"/>
    </Sequence>)"));
  ASSERT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(c.i, 11);
  EXPECT_DOUBLE_EQ(c.d, 2.5);
  EXPECT_TRUE(c.b);
  EXPECT_EQ(c.s, "from bb");
  EXPECT_EQ(c.v, (std::vector<double> { 1, 2.5, -3 }));
  EXPECT_EQ(c.names, (std::vector<std::string> { "a", "b", "c" }));
  EXPECT_DOUBLE_EQ(c.p.y, -2);
  EXPECT_EQ(c.mode, Mode::FAST);
  EXPECT_NE(c.missing_error.find("port [never_set] has no value"), std::string::npos) << c.missing_error;
  EXPECT_DOUBLE_EQ(t.rootBlackboard()->get<double>("result"), 5.0);
  EXPECT_EQ(t.rootBlackboard()->get<int>("default_out"), 9);
}

TEST(Ports, ErrorsNameThePortAndTheEntry)
{
  NodeFactory f;
  Captured c;
  f.registerBuilder(makeManifest<PortsProbe>("Probe"), [&c](const std::string& n, const NodeConfig& cfg)
                    { return std::make_unique<PortsProbe>(n, cfg, &c); });
  Tree t = f.createTreeFromText(wrapMain(R"(<Probe d="{nothing}"/>)"));
  try
  {
    t.tickOnce();
    FAIL();
  }
  catch (const std::exception& ex)
  {
    EXPECT_NE(std::string(ex.what()).find("port [d] refers to blackboard entry [nothing], which is empty"),
              std::string::npos)
        << ex.what();
  }
}

TEST(Ports, RuntimeRegisteredConverter)
{
  struct Rgb
  {
    int r = 0;
  };
  registerStringConverter<Rgb>([](StringView t) { return Rgb { convertFromString<int>(t) * 2 }; });
  EXPECT_EQ(convertFromString<Rgb>("21").r, 42);
}

TEST(Ports, StringConversions)
{
  EXPECT_EQ(convertFromString<int>(" 42 "), 42);
  EXPECT_EQ(convertFromString<int>("0x1F"), 31);
  EXPECT_THROW(convertFromString<int>("4.5"), RuntimeError);
  EXPECT_THROW(convertFromString<unsigned>("99999999999"), RuntimeError);
  EXPECT_DOUBLE_EQ(convertFromString<double>("-1e-3"), -1e-3);
  EXPECT_TRUE(convertFromString<bool>("True"));
  EXPECT_THROW(convertFromString<bool>("yes"), RuntimeError);
  EXPECT_EQ(convertFromString<NodeStatus>("SKIPPED"), NodeStatus::SKIPPED);
  EXPECT_EQ(convertFromString<std::vector<int>>("1;2;3").size(), 3u);
  EXPECT_TRUE(convertFromString<std::vector<int>>("").empty());
}
