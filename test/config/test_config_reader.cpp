// The strict reader every configuration goes through: messages name the file,
// the line or "--set", and the dotted key; ranges, types, unknown keys; the
// deep merge, the --set applier and the path resolver.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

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
  const pc::Source src = pc::Source::composed("c.yaml", {});
  try {
    pc::Value(doc, "", src)["k"].number(pc::atLeast(0));
    FAIL();
  } catch (const pc::ConfigError& e) {
    EXPECT_STREQ(e.what(), "c.yaml: k: must be >= 0, got -1");
  }
}

// A composed document's messages name the origin the host recorded for the key, or for the
// nearest key above it with the rest of the key; lines of the composed text are never used.
TEST(ConfigReader, ComposedDocumentsNameTheOriginOfEachKey) {
  const YAML::Node doc = pc::parse("\n\nm: {a: -1, b: {c: x}}\nl: [1, -2]\n", "c.yaml");
  const pc::Source src = pc::Source::composed(
      "c.yaml", {{"m", "s.yaml:4: controller.m"}, {"m.a", "s.yaml: --set controller.m.a"}, {"l", "base.yaml:9: l"}});
  const pc::Value root(doc, "", src);
  const auto message = [](const auto& read) {
    try {
      read();
    } catch (const pc::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message([&] { root["m"]["a"].number(pc::atLeast(0)); }), "s.yaml: --set controller.m.a: must be >= 0, got -1");
  EXPECT_EQ(message([&] { root["m"]["b"]["c"].number(); }), "s.yaml:4: controller.m.b.c: must be a number, got 'x'");
  EXPECT_EQ(message([&] { root["l"][1].number(pc::atLeast(0)); }), "base.yaml:9: l.1: must be >= 0, got -2");
  EXPECT_EQ(message([&] { root.required("k"); }), "c.yaml: k: missing (required)");  // no origin: the file
  EXPECT_EQ(message([&] { root["l"].requireMap(); }), "base.yaml:9: l: must be a map, got a list");
  EXPECT_EQ(message([&] { pc::Value(doc["l"], "", src).requireMap(); }), "c.yaml: (top level): must be a map, got a list");
  EXPECT_EQ(src.at("m.zz"), "s.yaml:4: controller.m.zz");  // a check after reading names the same place
  // A key that only shares a prefix with a recorded one is not under it.
  EXPECT_EQ(pc::Source::composed("c.yaml", {{"m", "s.yaml:4: controller.m"}}).at("mm.a"), "c.yaml: mm.a");
}

// A `base:` naming a device is refused by its type, before any read (/dev/zero would never end).
TEST(ConfigReader, ABaseThatIsADeviceIsRefused) {
  const std::string file = ::testing::TempDir() + "base_device.yaml";
  std::ofstream(file) << "base: /dev/zero\nqp: {}\n";
  try {
    pc::loadComposed(file);
    FAIL() << "no error";
  } catch (const pc::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(file + ":1: base: cannot read '/dev/zero': not a regular file"), std::string::npos)
        << e.what();
  }
}

// Every reader is safe whatever its Value holds: a missing key (also below a
// missing key, or below a scalar), an index past the end or of a map. Each
// query answers, each read throws ConfigError "missing (required)" at the
// nearest line there is; none lets a YAML::Exception escape.
TEST(ConfigReader, MissingValuesAreSafeToQueryAndToRead) {
  const std::string doc = "a: 1\nl: [1]\nm: {x: 2}\n";
  for (const char* what : {"nothing.below", "a.member", "l.5", "m.0", "m.x.y.z"}) {
    SCOPED_TRACE(what);
    const YAML::Node root = pc::parse(doc, "c.yaml");
    const pc::Source src("c.yaml");
    const pc::Value top(root, "", src);
    // Walk the dotted path with the reader's own operators.
    pc::Value v = top;
    std::string rest = what;
    for (std::size_t dot; !rest.empty(); rest = dot == std::string::npos ? "" : rest.substr(dot + 1)) {
      dot = rest.find('.');
      const std::string part = rest.substr(0, dot);
      v = part.find_first_not_of("0123456789") == std::string::npos ? v[std::stoul(part)] : v[part];
    }
    EXPECT_EQ(v.path(), what);
    EXPECT_FALSE(v.defined());
    EXPECT_FALSE(v.isNull());
    EXPECT_FALSE(v.isMap());
    EXPECT_FALSE(v.isList());
    EXPECT_FALSE(v.isScalar());
    EXPECT_EQ(v.size(), 0u);
    EXPECT_FALSE(v.has("k"));
    EXPECT_EQ(v.keyLine("k"), 0);
    EXPECT_FALSE(v["k"][3].defined());
    EXPECT_EQ(v.number("k", 7.0), 7.0);
    const std::vector<std::function<void()>> reads = {
        [&] { v.number(); },           [&] { v.integer(0, 9); },        [&] { v.boolean(); },
        [&] { v.text(); },             [&] { v.name(); },               [&] { v.oneOf({"a"}); },
        [&] { v.numbers(3); },         [&] { v.names(); },              [&] { v.requireMap(); },
        [&] { v.requireList(); },      [&] { v.allowKeys({"a"}); },     [&] { v.entries(); },
        [&] { v.required("k"); },      [&] { v[0].number(); }};
    for (std::size_t i = 0; i < reads.size(); ++i) {
      SCOPED_TRACE("read " + std::to_string(i));
      try {
        reads[i]();
        ADD_FAILURE() << "no error";
      } catch (const pc::ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("missing (required)"), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).rfind("c.yaml:", 0), 0u) << e.what();
      }
    }
  }
  // The position is the nearest node that is there: the scalar, the list, the map.
  EXPECT_EQ(errorOf("a: 1\nl: [1]\n", [](const pc::Value& v) { v["l"][4].number(); }), "c.yaml:2: l.4: missing (required)");
  EXPECT_EQ(errorOf("a: 1\nm:\n  x: 2\n", [](const pc::Value& v) { v["m"]["y"]["z"].text(); }),
            "c.yaml:3: m.y.z: missing (required)");
}

// Keys are names: a null key (what the config fuzzer found in one reader), an
// empty one or a list as a key is refused at its own line by every reader that
// walks a map, instead of reaching the caller as "?" or as a YAML exception.
TEST(ConfigReader, AKeyThatIsNoNameIsAnError) {
  auto entries = [](const pc::Value& v) { v["k"].entries(); };
  auto allow = [](const pc::Value& v) { v["k"].allowKeys({"a"}); };
  EXPECT_EQ(errorOf("k: {a: 1, , x: 2}\n", entries), "c.yaml:1: k.(key): a key must be a name, got null");
  EXPECT_EQ(errorOf("k:\n  a: 1\n  ~: 2\n", entries), "c.yaml:3: k.(key): a key must be a name, got null");
  EXPECT_EQ(errorOf("k:\n  a: 1\n  '': 2\n", allow), "c.yaml:3: k.(key): a key must be a name, got ''");
  EXPECT_EQ(errorOf("k:\n  [1, 2]: 2\n", allow), "c.yaml:2: k.(key): a key must be a name, got a list");
  EXPECT_EQ(errorOf("k: {a: 1, b: 2}\n", entries), "(no error)");
}
