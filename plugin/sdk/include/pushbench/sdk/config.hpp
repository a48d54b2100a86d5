// Strict YAML configuration reading, shared by the host (scenarios) and the
// plugins (controller configurations): every key known, every value typed and
// range-checked, and every error one line
//   FILE:LINE: dotted.key: problem        (a value read from the file)
//   FILE: --set dotted.key: problem       (a value a --set override replaced)
// Also the one deep merge, the one `--set KEY=VALUE` applier, the one
// relative-path resolver and the one composition of a file over its `base:`.
//
// Header only (it ships with the SDK); needs yaml-cpp.
#pragma once

#include <yaml-cpp/yaml.h>

#include "pushbench/sdk/config_error.hpp"
#include "pushbench/sdk/input_file.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pb::config {

// Numbers in messages: the shortest text that reads back to the same double
// (0.6, 1e-09; never 0.59999999999999998).
inline std::string formatValue(double v) {
  char b[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    if (std::strtod(b, nullptr) == v || std::isnan(v)) break;
  }
  return b;
}

inline std::string joinKey(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

// "a map", "a list", "null", "'text'": what a value is, for "got ..." messages.
inline std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    default: return "nothing";
  }
}

// The allowed interval of a number. The lower end may be open; infinities are
// refused unless `infinite_ok` (e.g. a time meaning "until the end").
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool infinite_ok = false;

  Range orInfinite() const {
    Range r = *this;
    r.infinite_ok = true;
    return r;
  }
};
inline Range any() { return {}; }
inline Range atLeast(double lo) { return {lo}; }
inline Range above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true}; }
inline Range atMost(double hi) { return {-std::numeric_limits<double>::infinity(), hi}; }
inline Range between(double lo, double hi) { return {lo, hi}; }
inline Range aboveUpTo(double lo, double hi) { return {lo, hi, true}; }

// Where each key of a composed configuration came from: dotted key (list
// elements by index, "tasks.0.kp") -> how a message names it, "FILE:LINE: key"
// or "FILE: --set key" (Source::where of the layer that set it last), with the
// key as that layer writes it (the scenario's `controller:` map writes
// "controller.key").
using Origins = std::map<std::string, std::string>;

// Which document is read: the name used in messages, the dotted keys that
// --set replaced (a value at or under one of them is reported as "--set KEY"),
// and where its lines come from: the document's own (a file read as it is), or,
// for a document composed from several (`base:` files, a scenario's `controller:`
// map, --set) and perhaps re-emitted (its lines are not the files'), the Origins
// recorded while composing it (Source::composed; the host hands a plugin its own).
class Source {
 public:
  explicit Source(std::string file, std::set<std::string> overridden = {})
      : file_(std::move(file)), overridden_(std::move(overridden)) {}

  // A composed document: a message about a key names the origin of the key, or of the
  // nearest map above it, with the rest of the key; without one (no Origins were given,
  // or the key is the top level), "FILE: key". `overridden` as above, for --set applied
  // after composing (a scenario's).
  static Source composed(std::string file, Origins origins, std::set<std::string> overridden = {}) {
    Source s(std::move(file), std::move(overridden));
    s.composed_ = true;
    s.origins_ = std::move(origins);
    return s;
  }

  const std::string& file() const { return file_; }
  const Origins& origins() const { return origins_; }

  bool fromOverride(const std::string& path) const {
    for (const auto& o : overridden_)
      if (path == o || path.rfind(o + ".", 0) == 0) return true;
    return false;
  }

  // The --set key that made the map at `path` ("" if none): a node without a
  // position on the way to an overridden key was created by that --set
  // (`--set physic.friction=1` makes `physic`), not read from the file.
  std::string createdBy(const YAML::Node& node, const std::string& path) const {
    if (path.empty() || (node.IsDefined() && !node.Mark().is_null())) return "";
    for (const auto& o : overridden_)
      if (o.rfind(path + ".", 0) == 0) return o;
    return "";
  }

  std::string where(const YAML::Node& node, const std::string& path) const {
    const std::string key = path.empty() ? std::string("(top level)") : path;
    if (fromOverride(path)) return file_ + ": --set " + key;
    if (composed_)
      if (std::string o = origin(path); !o.empty()) return o;
    if (const std::string set = createdBy(node, path); !set.empty()) return file_ + ": --set " + set;
    if (!composed_ && node.IsDefined() && !node.Mark().is_null()) return file_ + ":" + std::to_string(node.Mark().line + 1) + ": " + key;
    return file_ + ": " + key;
  }
  // The place of a dotted key checked after reading (a name the model lacks, ...).
  std::string at(const std::string& path) const { return where(YAML::Node(YAML::NodeType::Undefined), path); }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& path, const std::string& problem) const {
    throw ConfigError(where(node, path) + ": " + problem);
  }
  [[noreturn]] void failAt(const std::string& path, const std::string& problem) const {
    throw ConfigError(at(path) + ": " + problem);
  }
  [[noreturn]] void failFile(const std::string& problem) const { throw ConfigError(file_ + ": " + problem); }

 private:
  // The origin of `path` or of the nearest key above it that has one, with the rest of `path`;
  // "" if none has.
  std::string origin(const std::string& path) const {
    for (std::string prefix = path; !prefix.empty();) {
      if (auto it = origins_.find(prefix); it != origins_.end()) return it->second + path.substr(prefix.size());
      const std::size_t cut = prefix.find_last_of('.');
      prefix.resize(cut == std::string::npos ? 0 : cut);
    }
    return "";
  }

  std::string file_;
  std::set<std::string> overridden_;
  bool composed_ = false;
  Origins origins_;
};

// A YAML node with its dotted key path and its Source: every read names its key.
// A missing key is an undefined Value (defined() false); reading it fails with
// "missing (required)" at the line of the nearest map that is there. Safe by
// construction: whatever a Value holds (a missing key, an index past the end,
// a member of a scalar, yaml-cpp's "zombie" node of a const lookup), every
// member function either answers or throws ConfigError, never YAML::Exception.
class Value {
 public:
  Value(const YAML::Node& node, std::string path, const Source& source)
      : Value(node, YAML::Node(YAML::NodeType::Undefined), std::move(path), source) {}

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const Source& source() const { return *src_; }

  bool defined() const { return node_.IsDefined(); }
  bool isNull() const { return node_.IsNull(); }
  bool isMap() const { return node_.IsMap(); }
  bool isList() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }
  std::size_t size() const { return node_.size(); }
  // Present and not null.
  bool has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull(); }

  Value operator[](const std::string& key) const {
    return Value(node_.IsMap() ? node_[key] : undefined(), anchor_, joinKey(path_, key), *src_);
  }
  Value operator[](std::size_t i) const {
    return Value(node_.IsSequence() && i < node_.size() ? node_[i] : undefined(), anchor_,
                 path_ + "." + std::to_string(i), *src_);
  }

  [[noreturn]] void fail(const std::string& problem) const { src_->fail(anchor_, path_, problem); }

  void requireMap() const {
    if (!node_.IsMap()) failType("must be a map");
  }
  void requireList() const {
    if (!node_.IsSequence()) failType("must be a list");
  }
  // A map whose keys are all in `allowed`: a typo must not fall back to a default.
  void allowKeys(const std::set<std::string>& allowed) const {
    requireMap();
    for (const auto& kv : node_) {
      const std::string key = keyOf(kv.first);
      if (allowed.count(key)) continue;
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      src_->fail(kv.first, joinKey(path_, key), "unknown key (allowed: " + list + ")");
    }
  }
  // The entries of a map, in document order, with their key's own position.
  std::vector<std::pair<std::string, Value>> entries() const {
    requireMap();
    std::vector<std::pair<std::string, Value>> out;
    for (const auto& kv : node_) {
      const std::string key = keyOf(kv.first);
      out.emplace_back(key, Value(kv.second, kv.first, joinKey(path_, key), *src_));
    }
    return out;
  }
  // The line of a map key (1-based), 0 when unknown.
  int keyLine(const std::string& key) const {
    if (!node_.IsMap()) return 0;
    for (const auto& kv : node_)
      if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.first.Mark().is_null() ? 0 : kv.first.Mark().line + 1;
    return 0;
  }

  double number(const Range& r = {}) const {
    if (!node_.IsScalar()) failType("must be a number");
    double v = 0.0;
    try {
      v = node_.as<double>();
    } catch (const YAML::Exception&) {
      failType("must be a number");
    }
    if (std::isnan(v)) fail("must be a number, got NaN");
    if (std::isinf(v) && !r.infinite_ok) fail("must be finite, got " + formatValue(v));
    if (r.lo_open ? !(v > r.lo) : !(v >= r.lo))
      fail(std::string("must be ") + (r.lo_open ? "> " : ">= ") + formatValue(r.lo) + ", got " + formatValue(v));
    if (!(v <= r.hi)) fail("must be <= " + formatValue(r.hi) + ", got " + formatValue(v));
    return v;
  }
  long integer(long lo, long hi) const {
    long v = 0;
    if (!node_.IsScalar()) failType("must be an integer");
    try {
      v = node_.as<long>();
    } catch (const YAML::Exception&) {
      failType("must be an integer");
    }
    if (v < lo || v > hi)
      fail("must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
    return v;
  }
  bool boolean() const {
    if (!node_.IsScalar()) failType("must be true or false");
    try {
      return node_.as<bool>();
    } catch (const YAML::Exception&) {
      failType("must be true or false");
    }
  }
  std::string text() const {
    if (!node_.IsScalar()) failType("must be a string");
    return node_.Scalar();
  }
  // A non-empty string.
  std::string name() const {
    if (!node_.IsScalar() || node_.Scalar().empty()) failType("must be a name");
    return node_.Scalar();
  }
  // One of `choices`: "must be a, b or c, got 'x'".
  std::string oneOf(std::initializer_list<const char*> choices) const {
    const std::string v = text();
    std::string all;
    std::size_t i = 0;
    for (const char* c : choices) {
      if (v == c) return v;
      all += (i == 0 ? "" : (i + 1 == choices.size() ? " or " : ", ")) + std::string(c);
      ++i;
    }
    fail("must be " + all + ", got '" + v + "'");
  }
  // A list of exactly `n` numbers, each in `r`.
  std::vector<double> numbers(std::size_t n, const Range& r = {}) const {
    if (!defined()) fail("missing (required)");
    if (!node_.IsSequence() || node_.size() != n)
      fail("must be a list of " + std::to_string(n) + " numbers, got " + describe(node_) +
           (node_.IsSequence() ? " of " + std::to_string(node_.size()) : ""));
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = (*this)[i].number(r);
    return v;
  }
  // A list of names (possibly empty).
  std::vector<std::string> names() const {
    if (!node_.IsSequence()) failType("must be a list of names");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < node_.size(); ++i) out.push_back((*this)[i].name());
    return out;
  }

  // Map members with a default for a missing key (a present null is an error).
  double number(const std::string& key, double def, const Range& r = {}) const {
    const Value v = (*this)[key];
    return v.defined() ? v.number(r) : def;
  }
  long integer(const std::string& key, long def, long lo, long hi) const {
    const Value v = (*this)[key];
    return v.defined() ? v.integer(lo, hi) : def;
  }
  bool boolean(const std::string& key, bool def) const {
    const Value v = (*this)[key];
    return v.defined() ? v.boolean() : def;
  }
  std::string text(const std::string& key, const std::string& def) const {
    const Value v = (*this)[key];
    return v.defined() ? v.text() : def;
  }
  // A member that must be there.
  Value required(const std::string& key) const {
    const Value v = (*this)[key];
    if (!v.defined()) v.fail("missing (required)");
    return v;
  }

 private:
  // `anchor`: where a message about this value points when the node itself
  // has no position (the nearest defined node above it).
  Value(const YAML::Node& node, const YAML::Node& anchor, std::string path, const Source& source)
      : node_(node.IsDefined() ? node : undefined()),
        anchor_(node.IsDefined() ? node : anchor),
        path_(std::move(path)),
        src_(&source) {}

  // A valid node of type Undefined: unlike yaml-cpp's invalid "zombie" node,
  // every query on it answers instead of throwing YAML::InvalidNode.
  static YAML::Node undefined() { return YAML::Node(YAML::NodeType::Undefined); }

  // "PROBLEM, got WHAT" for a value of the wrong kind; "missing (required)" for none.
  [[noreturn]] void failType(const std::string& problem) const {
    if (!defined()) fail("missing (required)");
    fail(problem + ", got " + describe(node_));
  }

  // A map key as text: keys are names, so a null, empty, list or map key is refused where it stands.
  std::string keyOf(const YAML::Node& key) const {
    if (!key.IsScalar() || key.Scalar().empty())
      src_->fail(key, joinKey(path_, "(key)"), "a key must be a name, got " + (key.IsScalar() ? std::string("''") : describe(key)));
    return key.Scalar();
  }

  YAML::Node node_;
  YAML::Node anchor_;
  std::string path_;
  const Source* src_;
};

// Parse YAML text; a syntax error reads "FILE:LINE: invalid YAML: ...". An
// empty document is an empty map.
inline YAML::Node parse(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  return root;
}

// The document as YAML text (what a plugin receives), ending in a newline.
inline std::string emit(const YAML::Node& node) {
  YAML::Emitter e;
  e << node;
  return std::string(e.c_str()) + "\n";
}

// Deep merge: maps merge key by key, anything else in `over` replaces `base`.
inline YAML::Node merge(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : over) {
    const std::string key = kv.first.Scalar();
    if (out[key].IsDefined())
      out[key] = merge(out[key], kv.second);
    else
      out[key] = YAML::Clone(kv.second);
  }
  return out;
}

// Apply one "--set a.b.0.c=VALUE" (VALUE is YAML) to `root`; returns the key.
// Missing maps on the way are created; list elements must exist.
inline std::string applySet(YAML::Node& root, const std::string& spec, const Source& src) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) src.failFile("--set " + spec + ": expected KEY=VALUE");
  const std::string key = spec.substr(0, eq);
  const std::string value_text = spec.substr(eq + 1);
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  for (const auto& part : parts)
    if (part.empty()) src.failFile("--set " + key + ": empty component in the key path");
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    src.failFile("--set " + key + ": value is not valid YAML: " + e.msg);
  }
  if (value_text.empty()) src.failFile("--set " + key + ": empty value");

  YAML::Node cur = root;
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    YAML::Node next;
    if (cur.IsSequence()) {
      char* end = nullptr;
      const long idx = std::strtol(part.c_str(), &end, 10);
      if (*end != '\0' || idx < 0 || static_cast<std::size_t>(idx) >= cur.size())
        src.failFile("--set " + key + ": '" + walked + "' is a list of " + std::to_string(cur.size()) +
                     ", no element '" + part + "'");
      if (last) {
        cur[static_cast<std::size_t>(idx)] = value;
        return key;
      }
      next.reset(cur[static_cast<std::size_t>(idx)]);
    } else if (cur.IsMap() || cur.IsNull()) {
      if (last) {
        cur[part] = value;
        return key;
      }
      if (!cur[part].IsDefined() || cur[part].IsNull()) {
        // A missing map is made; a missing list is not (its element would become a map key "0").
        const std::string& next_part = parts[i + 1];
        if (next_part.find_first_not_of("0123456789") == std::string::npos)
          src.failFile("--set " + key + ": there is no list '" + joinKey(walked, part) + "' (so no element " + next_part +
                       "); set the whole list, e.g. --set " + joinKey(walked, part) + "=[...]");
        cur[part] = YAML::Node(YAML::NodeType::Map);
      }
      next.reset(cur[part]);
    } else {
      src.failFile("--set " + key + ": '" + walked + "' is " + describe(cur) + ", not a map or list");
    }
    walked = joinKey(walked, part);
    cur.reset(next);
  }
  return key;
}

// A path written in a configuration, relative to the folder of the file that
// names it; absolute and normalised.
inline std::string resolvePath(const std::string& base_dir, const std::string& p) {
  std::filesystem::path path(p);
  if (path.is_relative()) path = std::filesystem::path(base_dir) / path;
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(path, ec);
  return (ec ? path : abs).lexically_normal().string();
}

// The bytes of a file, read with the bounds of pushbench/sdk/input_file.hpp (a regular file of
// at most kMaxInputFileBytes: a device or FIFO named as a `base:` or a campaign must not hang the
// reader); ConfigError "PATH: cannot read the file: PROBLEM".
inline std::string readFile(const std::string& path) {
  std::string text, problem;
  if (!pb::sdk::readInputFile(path, text, problem)) throw ConfigError(path + ": cannot read the file: " + problem);
  return text;
}

// Records the place of every key and list element of `node` (the document at
// `path` of `src`) under `prefix` + its dotted path; what a later layer
// replaces is re-recorded (a map merges, anything else replaces the subtree).
inline void recordOrigins(const YAML::Node& node, const std::string& path, const std::string& key_prefix,
                          const Source& src, Origins& out) {
  if (!node.IsMap() && !node.IsSequence()) return;
  for (std::size_t i = 0; node.IsSequence() && i < node.size(); ++i) {
    const std::string p = joinKey(path, std::to_string(i));
    out[p] = src.where(node[i], joinKey(key_prefix, p));
    recordOrigins(node[i], p, key_prefix, src, out);
  }
  for (const auto& kv : node) {
    if (!node.IsMap() || !kv.first.IsScalar()) continue;
    const std::string p = joinKey(path, kv.first.Scalar());
    if (!kv.second.IsMap())
      for (auto it = out.lower_bound(p + "."); it != out.end() && it->first.rfind(p + ".", 0) == 0;) it = out.erase(it);
    out[p] = src.where(kv.first, joinKey(key_prefix, p));
    recordOrigins(kv.second, p, key_prefix, src, out);
  }
}

// How many files a chain of `base:` may hold below the file named.
constexpr int kMaxBaseDepth = 8;

// A configuration document composed over its bases: when its top level has
// `base: FILE` (relative to the file), that file's document (itself composed
// the same way) with this one deep-merged over it, without the `base` key. A
// chain is at most kMaxBaseDepth bases deep; a file that is its own base,
// directly or further down, is refused. `origins`, when given, receives the
// place of every key of the result (the file that set it last). `localize`,
// when given, is called on each base's document with that base's folder
// before merging (to make its relative paths absolute: a path in a base names
// a file beside the base, not beside the document that uses it). `top_dir`
// is the folder the top document's `base:` is relative to (default: its file's).
using Localize = std::function<void(YAML::Node& doc, const std::string& dir)>;
inline YAML::Node composeOverBases(const YAML::Node& top, const std::string& top_file, Origins* origins = nullptr,
                                   const Localize& localize = {}, const std::string& top_dir = "") {
  std::vector<std::pair<std::string, YAML::Node>> chain{{top_file, top}};  // the file, its base, its base's base, ...
  std::vector<std::string> seen;                                            // their canonical paths
  for (;;) {
    const auto& [file, doc] = chain.back();
    std::error_code ec;
    const std::filesystem::path canon = std::filesystem::weakly_canonical(file, ec);
    seen.push_back(ec ? file : canon.string());
    if (!doc.IsMap() || !doc["base"].IsDefined()) break;
    const Source src(file);
    const Value base_key = Value(doc, "", src)["base"];
    const std::string dir =
        chain.size() == 1 && !top_dir.empty() ? top_dir : std::filesystem::path(file).parent_path().string();
    const std::string base_path = resolvePath(dir.empty() ? "." : dir, base_key.name());
    const std::filesystem::path base_canon = std::filesystem::weakly_canonical(base_path, ec);
    const std::string base_id = ec ? base_path : base_canon.string();
    for (const auto& s : seen)
      if (s == base_id) base_key.fail("'" + base_path + "' is already in this chain of bases (a cycle)");
    if (static_cast<int>(chain.size()) > kMaxBaseDepth)
      base_key.fail("more than " + std::to_string(kMaxBaseDepth) + " bases in a chain (" + top_file + " and below)");
    std::string text, problem;
    if (!pb::sdk::readInputFile(base_path, text, problem)) base_key.fail("cannot read '" + base_path + "': " + problem);
    YAML::Node base_doc = parse(text, base_path);
    if (!base_doc.IsMap()) base_key.fail("'" + base_path + "' is " + describe(base_doc) + ", not a YAML map");
    if (localize) {
      const std::string base_dir = std::filesystem::path(base_path).parent_path().string();
      localize(base_doc, base_dir.empty() ? "." : base_dir);
    }
    chain.emplace_back(base_path, base_doc);
  }
  YAML::Node out;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    YAML::Node doc = it->second;
    if (doc.IsMap()) doc.remove("base");
    if (origins) recordOrigins(doc, "", "", Source(it->first), *origins);
    out = it == chain.rbegin() ? doc : merge(out, doc);
  }
  return out;
}

// The file at `path` as one document composed over its bases (composeOverBases).
inline YAML::Node loadComposed(const std::string& path, Origins* origins = nullptr) {
  return composeOverBases(parse(readFile(path), path), path, origins);
}

}  // namespace pb::config
