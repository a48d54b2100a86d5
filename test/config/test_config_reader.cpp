// The strict reader every configuration goes through: messages name the file,
// the line or "--set", and the dotted key; ranges, types, unknown keys; the
// deep merge, the --set applier and the path resolver.
#include <gtest/gtest.h>

#include <pushbench/sdk/config.hpp>

namespace pc = pb::config;

namespace {

// The message of what `read` throws on `text` (with the keys `overridden` marked as --set).
template <class F>
std::string errorOf(const std::string& text, F read, std::set<std::string> overridden = {}) {
  const YAML::Node doc = pc::parse(text, "c.yaml");
  const pc::Source src("c.yaml", std::move(overridden));
  try {
    read(pc::Value(doc, "", src));
  } catch (const pc::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(ConfigReader, RangesAreOneArgumentAndNameTheirBound) {
  auto k = [](const pc::Range& r) {
    return [=](const pc::Value& v) { v["k"].number(r); };
  };
  EXPECT_EQ(errorOf("k: -1\n", k(pc::atLeast(0))), "c.yaml:1: k: must be >= 0, got -1");
  EXPECT_EQ(errorOf("k: 0\n", k(pc::above(0))), "c.yaml:1: k: must be > 0, got 0");
  EXPECT_EQ(errorOf("k: 2\n", k(pc::between(0, 1))), "c.yaml:1: k: must be <= 1, got 2");
  EXPECT_EQ(errorOf("k: 0.1\n", k(pc::aboveUpTo(0, 0.1))), "(no error)");
  EXPECT_EQ(errorOf("k: .inf\n", k(pc::atLeast(0))), "c.yaml:1: k: must be finite, got inf");
  EXPECT_EQ(errorOf("k: .inf\n", k(pc::atLeast(0).orInfinite())), "(no error)");
  EXPECT_EQ(errorOf("k: .nan\n", k(pc::any().orInfinite())), "c.yaml:1: k: must be a number, got NaN");
}

TEST(ConfigReader, TypesAndUnknownKeys) {
  EXPECT_EQ(errorOf("a:\n  b: x\n", [](const pc::Value& v) { v["a"]["b"].number(); }),
            "c.yaml:2: a.b: must be a number, got 'x'");
  EXPECT_EQ(errorOf("n: 1.5\n", [](const pc::Value& v) { v["n"].integer(0, 9); }),
            "c.yaml:1: n: must be an integer, got '1.5'");
  EXPECT_EQ(errorOf("n: 10\n", [](const pc::Value& v) { v["n"].integer(0, 9); }), "c.yaml:1: n: must be in [0, 9], got 10");
  EXPECT_EQ(errorOf("b: maybe\n", [](const pc::Value& v) { v["b"].boolean(); }),
            "c.yaml:1: b: must be true or false, got 'maybe'");
  EXPECT_EQ(errorOf("s: c\n", [](const pc::Value& v) { v["s"].oneOf({"a", "b"}); }), "c.yaml:1: s: must be a or b, got 'c'");
  EXPECT_EQ(errorOf("l: [1, 2]\n", [](const pc::Value& v) { v["l"].numbers(3); }),
            "c.yaml:1: l: must be a list of 3 numbers, got a list of 2");
  EXPECT_EQ(errorOf("l: [1, x]\n", [](const pc::Value& v) { v["l"].numbers(2); }), "c.yaml:1: l.1: must be a number, got 'x'");
  EXPECT_EQ(errorOf("a: 1\nbb: 2\n", [](const pc::Value& v) { v.allowKeys({"a", "b"}); }),
            "c.yaml:2: bb: unknown key (allowed: a, b)");
  EXPECT_EQ(errorOf("a: 1\n", [](const pc::Value& v) { v.required("z"); }), "c.yaml:1: z: missing (required)");
  EXPECT_EQ(errorOf("[1]\n", [](const pc::Value& v) { v.requireMap(); }), "c.yaml:1: (top level): must be a map, got a list");
}

TEST(ConfigReader, DefaultsOnlyForMissingKeys) {
  const YAML::Node doc = pc::parse("a: 2\nn: ~\n", "c.yaml");
  const pc::Source src("c.yaml");
  const pc::Value v(doc, "", src);
  EXPECT_EQ(v.number("a", 7.0), 2.0);
  EXPECT_EQ(v.number("missing", 7.0), 7.0);
  EXPECT_THROW(v.number("n", 7.0), pc::ConfigError);  // a present null is not "missing"
  EXPECT_FALSE(v.has("n"));
  EXPECT_TRUE(v.has("a"));
}

TEST(ConfigReader, SetOverridesAreNamedAsTheSource) {
  YAML::Node doc = pc::parse("a:\n  b: 1\nl: [1, 2]\n", "c.yaml");
  const pc::Source plain("c.yaml");
  EXPECT_EQ(pc::applySet(doc, "a.b=-3", plain), "a.b");
  EXPECT_EQ(pc::applySet(doc, "l.1=5", plain), "l.1");
  EXPECT_EQ(pc::applySet(doc, "x.y.z=on", plain), "x.y.z");  // missing maps are created
  EXPECT_EQ(doc["a"]["b"].as<double>(), -3);
  EXPECT_EQ(doc["l"][1].as<double>(), 5);
  EXPECT_TRUE(doc["x"]["y"]["z"].as<bool>());
  const pc::Source src("c.yaml", {"a.b"});
  try {
    pc::Value(doc, "", src)["a"]["b"].number(pc::atLeast(0));
    FAIL() << "no error";
  } catch (const pc::ConfigError& e) {
    EXPECT_STREQ(e.what(), "c.yaml: --set a.b: must be >= 0, got -3");
  }
  auto err = [&](const std::string& spec) {
    try {
      pc::applySet(doc, spec, plain);
    } catch (const pc::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(err("l.2=1"), "c.yaml: --set l.2: 'l' is a list of 2, no element '2'");
  EXPECT_EQ(err("a.b.c=1"), "c.yaml: --set a.b.c: 'a.b' is '-3', not a map or list");
  EXPECT_EQ(err("a"), "c.yaml: --set a: expected KEY=VALUE");
}

TEST(ConfigReader, MergeIsDeepForMapsAndReplacesEverythingElse) {
  const YAML::Node base = pc::parse("a: {x: 1, y: 2}\nl: [1, 2]\n", "b.yaml");
  const YAML::Node over = pc::parse("a: {y: 3, z: 4}\nl: [9]\n", "o.yaml");
  const YAML::Node m = pc::merge(base, over);
  EXPECT_EQ(m["a"]["x"].as<int>(), 1);
  EXPECT_EQ(m["a"]["y"].as<int>(), 3);
  EXPECT_EQ(m["a"]["z"].as<int>(), 4);
  ASSERT_EQ(m["l"].size(), 1u);
  EXPECT_EQ(base["a"]["y"].as<int>(), 2);  // inputs untouched
}

TEST(ConfigReader, PathsResolveAgainstTheNamingFile) {
  EXPECT_EQ(pc::resolvePath("/r/scenarios", "../robots/x.urdf"), "/r/robots/x.urdf");
  EXPECT_EQ(pc::resolvePath("/r/scenarios", "/abs/y.yaml"), "/abs/y.yaml");
}

TEST(ConfigReader, ComposedDocumentsCanOmitLines) {
  const YAML::Node doc = pc::parse("k: -1\n", "c.yaml");
  const pc::Source src("c.yaml", {}, false);
  try {
    pc::Value(doc, "", src)["k"].number(pc::atLeast(0));
    FAIL();
  } catch (const pc::ConfigError& e) {
    EXPECT_STREQ(e.what(), "c.yaml: k: must be >= 0, got -1");
  }
}
