// `pushbench model inspect URDF ...` (docs/model.md).
#include <memory>

#include "commands.hpp"
#include "model_inspect.hpp"

namespace pb::cli {

void registerModel(CLI::App& app, int& exit_code) {
  CLI::App* model = app.add_subcommand("model", "the controller model of a URDF (docs/model.md)");
  model->require_subcommand(1);
  auto args = std::make_shared<ModelInspectArgs>();
  CLI::App* inspect = model->add_subcommand("inspect");
  addModelInspectOptions(*inspect, *args);
  inspect->callback([args, &exit_code] { exit_code = modelInspect(*args); });
}

}  // namespace pb::cli
