// libFuzzer target: the bytes are a controller configuration file, read by each
// reader a controller plugin runs on it (all on pushbench/sdk/config.hpp):
// the WBLC config, the `walking:` section and the adaptive controller's
// `adaptation:` section.
#include <cstddef>
#include <cstdint>
#include <string>

#include <yaml-cpp/yaml.h>

#include "pushbench/adaptation/adaptation.hpp"
#include "pushbench/locomotion/config.hpp"
#include "pushbench/sdk/config.hpp"
#include "pushbench/wblc/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.yaml";
  try {
    (void)pb::wblc::parseConfig(text, source);
  } catch (const pb::wblc::ConfigError&) {
  }
  try {
    (void)pb::locomotion::parseWalkingConfigText(text, source);
  } catch (const pb::locomotion::WalkingConfigError&) {
  }
  // The adaptive controller's split: the document, then its `adaptation:` section.
  YAML::Node root;
  try {
    root = pb::config::parse(text, source);
    pb::config::Value(root, "", pb::config::Source::composed(source, {})).requireMap();
  } catch (const pb::config::ConfigError&) {
    return 0;
  }
  try {
    (void)pb::adaptation::parseConfig(root["adaptation"], source);
  } catch (const pb::adaptation::AdaptationError&) {
  }
  return 0;
}
