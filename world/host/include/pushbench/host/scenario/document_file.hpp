// A host input document (a campaign, a tune): read through the strict reader (pb::config,
// docs/config.md), its errors as ScenarioError "FILE:LINE: key: problem", the paths inside it
// resolved against the file's folder.
#pragma once

#include <filesystem>
#include <string>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/sdk/config.hpp"

namespace pb::host {

// parse(root, file, base_dir) reads the document's root map into a Spec.
template <class Parse>
auto parseDocumentText(const std::string& text, const std::string& file, const std::string& base_dir, Parse parse) {
  try {
    YAML::Node doc = pb::config::parse(text, file);
    const pb::config::Source src(file);
    return parse(pb::config::Value(doc, "", src), file, base_dir);
  } catch (const pb::config::ConfigError& e) {
    throw ScenarioError(e.what());
  }
}

// The file at `path` (bounded as pb::config::readFile) through parseText(text, file, base_dir).
template <class ParseText>
auto loadDocumentFile(const std::string& path, ParseText parseText) {
  std::string text;
  try {
    text = pb::config::readFile(path);
  } catch (const pb::config::ConfigError& e) {
    throw ScenarioError(e.what());
  }
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  return parseText(text, path, dir.string());
}

}  // namespace pb::host
