// joint_pd — the reference controller plugin, and the template for writing your own.
//
//   tau_i = kp_i * (q_target_i - q_i) - kd_i * qd_i
//
// A joint-space PD to a fixed posture (no gravity feed-forward): enough to hold
// a hanging robot in its pose, and with kp = kd = 0 a "zero torque" controller.
//
// How to write a plugin (docs/abi.md has the full contract):
//   1. include <pushbench/sdk/plugin_glue.hpp> from the SDK (it brings the C ABI,
//      <pushbench/controller_abi.h>; a plugin may also implement that table by hand);
//   2. write a class with a constructor from pb::sdk::CreateContext (read the
//      configuration there, allocate everything), reset(), step() and the
//      telemetry accessors the glue header lists;
//   3. one PB_DEFINE_PLUGIN(Class, "name", "version", "description") line
//      defines the exported symbol; the glue catches every exception and
//      checks the state and command sizes;
//   4. build it with pushbench_add_controller(NAME sources...) from the SDK
//      (find_package(pushbench)), which sets hidden visibility and names the
//      file NAME.so.
// Rules this file follows, and so should yours:
//   - allocate in the constructor only; step() touches preallocated buffers;
//   - keep nothing of the create info or the state past the call (copy);
//   - map the host's joint order (joint_names) onto yours by name;
//   - reject configuration keys you do not know, and report errors as one line
//     "PLACE: KEY: PROBLEM", PLACE where the key came from (the host hands the
//     origin of every key over with the text): <pushbench/sdk/config.hpp>
//     does both (docs/config.md), and the glue tells the host that a
//     pb::config::ConfigError refused the configuration.
#include <pushbench/sdk/config.hpp>
#include <pushbench/sdk/plugin_glue.hpp>

#include <yaml-cpp/yaml.h>

#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace pc = pb::config;

// `kp: 100` (every joint) or `kp: {lKnee: 100, ...}` (missing joints: `fallback`).
std::vector<double> perJoint(const pc::Value& v, const std::vector<std::string>& joints, double fallback,
                             const pc::Range& range) {
  std::vector<double> out(joints.size(), fallback);
  if (!v.defined() || v.isNull()) return out;
  if (v.isScalar()) {
    out.assign(joints.size(), v.number(range));
    return out;
  }
  if (!v.isMap()) v.fail("must be a number or a map joint: number");
  for (const auto& [name, value] : v.entries()) {
    std::size_t i = 0;
    while (i < joints.size() && joints[i] != name) ++i;
    if (i == joints.size()) value.fail("no joint '" + name + "' in the robot");
    out[i] = value.number(range);
  }
  return out;
}

// The controller object: everything step() needs, sized in the constructor.
class JointPd {
 public:
  explicit JointPd(const pb::sdk::CreateContext& ctx) {
    // The host composed the document (file, bases, `controller:`, --set) and re-emitted it: its lines
    // are not the file's, and the origins it handed over name the place of each key instead.
    const pc::Source src =
        pc::Source::composed(ctx.config_path.empty() ? std::string("joint_pd config") : ctx.config_path, ctx.config_origins);
    const YAML::Node doc = pc::parse(ctx.config_text, src.file());
    const pc::Value config(doc, "", src);
    // Reject unknown keys: a misspelt "kd" must not silently become 0.
    config.allowKeys({"kp", "kd", "target"});
    kp_ = perJoint(config["kp"], ctx.joint_names, 0.0, pc::atLeast(0.0));
    kd_ = perJoint(config["kd"], ctx.joint_names, 0.0, pc::atLeast(0.0));
    target_ = perJoint(config["target"], ctx.joint_names, 0.0, pc::any());
    // Telemetry channels, one per joint: pd.err.<joint> = q_target - q.
    for (const auto& j : ctx.joint_names) channel_names_.push_back("pd.err." + j);
    channel_values_.assign(ctx.joint_names.size(), 0.0);
  }

  void reset(const pb_state&) {}

  // The hot path: no allocation, only preallocated buffers.
  void step(const pb_state& state, double* tau) {
    for (std::size_t i = 0; i < kp_.size(); ++i) {
      const double err = target_[i] - state.q[i];
      tau[i] = kp_[i] * err - kd_[i] * state.qd[i];
      channel_values_[i] = err;
    }
  }

  const std::vector<std::string>& telemetryNames() const { return channel_names_; }
  const double* telemetryValues() const { return channel_values_.data(); }

 private:
  std::vector<double> kp_, kd_, target_;  // [num_joints], host joint order
  std::vector<std::string> channel_names_;
  std::vector<double> channel_values_;
};

}  // namespace

// The one exported symbol (PB_EXPORT = default visibility; everything else is hidden).
PB_DEFINE_PLUGIN(JointPd, "joint_pd", "1.0.0", "joint-space PD to a configured posture (reference plugin)")
