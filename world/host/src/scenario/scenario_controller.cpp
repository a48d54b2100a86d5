#include "scenario_controller.hpp"

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/scenario/scenario_limits.hpp"

namespace pb::host {

namespace {

using pb::config::Value;

// The `controller:` map; null when there is none.
YAML::Node controllerOverlay(const Value& root) {
  const Value over = root["controller"];
  if (over.defined() && !over.isMap() && !over.isNull()) over.fail("must be a map, got " + pb::config::describe(over.node()));
  return over.defined() && over.isMap() ? over.node() : YAML::Node();
}

YAML::Node overlaid(const YAML::Node& config, const YAML::Node& overlay) {
  return overlay.IsMap() ? pb::config::merge(config, overlay) : config;
}

// The place of every key of the `controller:` map, as `controller.KEY` of the scenario (or its --set).
void overlayOrigins(const Value& root, const YAML::Node& overlay, pb::config::Origins& origins) {
  if (overlay.IsMap()) pb::config::recordOrigins(overlay, "", "controller", root.source(), origins);
}

// The file named at `file` (over its `base:`), with the `controller:` map deep-merged over it.
ControllerConfig compose(const Value& root, const Value& file, const YAML::Node& overlay, const std::string& base_dir) {
  if (!file.isScalar() || file.node().Scalar().empty())
    file.fail("must be a file path, got " + pb::config::describe(file.node()) +
              (file.isMap() ? "; a key of one controller's configuration is --set controller.KEY=VALUE (run), or "
                              "--set LABEL:controller.KEY=VALUE (compare, sweep, threshold)"
                            : ""));
  ControllerConfig out;
  out.path = pb::config::resolvePath(base_dir, file.text());
  std::string text, problem;
  if (!readInputFile(out.path, text, problem)) file.fail("cannot read '" + out.path + "': " + problem);
  out.text = pb::config::emit(overlaid(pb::config::loadComposed(out.path, &out.origins), overlay));
  overlayOrigins(root, overlay, out.origins);
  return out;
}

}  // namespace

std::map<std::string, ControllerConfig> parseControllerConfigs(const Value& root, const std::string& base_dir) {
  const YAML::Node overlay = controllerOverlay(root);
  std::map<std::string, ControllerConfig> configs;
  if (const Value f = root["controller_config"]; f.defined()) configs["default"] = compose(root, f, overlay, base_dir);
  if (const Value m = root["controller_configs"]; m.defined()) {
    if (!m.isMap() || m.size() == 0) m.fail("must be a map controller name: file, got " + pb::config::describe(m.node()));
    for (const auto& [name, file] : m.entries()) {
      if (name == "default" && configs.count("default"))
        m.source().fail(m.node()[name], file.path(), "given twice (controller_config is the default)");
      configs[name] = compose(root, file, overlay, base_dir);
    }
  }
  if (!configs.count("default")) {
    configs["default"].text = pb::config::emit(overlaid(YAML::Node(YAML::NodeType::Map), overlay));
    overlayOrigins(root, overlay, configs["default"].origins);
  }
  return configs;
}

}  // namespace pb::host
