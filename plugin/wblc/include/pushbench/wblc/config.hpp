// WBLC configuration: the YAML file robots/<robot>/wblc.yaml (docs/wblc.md
// documents every key), parsed and validated once in create().
//
// Every key is checked: an unknown key, a wrong type or an out-of-range value
// throws ConfigError with a one-line message "PLACE: key.path: problem", PLACE
// where the key came from (pb::config::Source::composed: the file line, base,
// scenario line or --set the host recorded), or the file when it recorded none.
// Per-joint gains are written either as one number for every joint or as a map
// {default: x, <joint>: y, ...}; they are resolved against the model's joint
// names by resolveGains().
#pragma once

#include <Eigen/Core>
#include <map>
#include <stdexcept>
#include <set>
#include <string>
#include <vector>

#include <pushbench/sdk/config_error.hpp>

#include "pushbench/locomotion/config.hpp"
#include "pushbench/wblc/trajectory.hpp"

namespace pb::config {
class Source;
}

namespace pb::wblc {

// A refused configuration (the plugin glue reports it as such to the host).
class ConfigError : public pb::config::ConfigError {
 public:
  using pb::config::ConfigError::ConfigError;
};

// A per-joint gain as written in the file.
struct GainSpec {
  double default_value = 0.0;
  std::map<std::string, double> per_joint;  // joint name -> value
};

// One entry of `tasks:`. The kinds and what each takes are listed once in
// taskKinds() (task.hpp): com, base_orientation, frame_position,
// frame_orientation, frame_pose, joint_posture, angular_momentum.
struct TaskConfig {
  std::string name;
  std::string type;
  // Task-space feedback on top of the reference acceleration, used only when
  // WblcConfig::task_feedback is on (a departure from eq. 4, docs/wblc.md):
  // xdd_cmd = xdd_ref + kp (x_ref - x) + kd (xd_ref - xd), per axis: 3-D tasks
  // use the first 3, frame_pose all 6 ([position; orientation]). The posture
  // task has one gain per joint (GainSpec then).
  Eigen::Matrix<double, 6, 1> kp = Eigen::Matrix<double, 6, 1>::Zero(), kd = Eigen::Matrix<double, 6, 1>::Zero();
  GainSpec posture_kp, posture_kd;
  // Posture target by joint name; joints not listed hold their value at reset().
  std::map<std::string, double> posture_target;
  // frame_* tasks: the model frame.
  std::string frame;
  // Position target (world); unset = the frame position at reset().
  bool position_from_reset = true;
  Eigen::Vector3d position_target = Eigen::Vector3d::Zero();
  // Orientation target (w, x, y, z) of the base / frame; unset = the orientation at reset().
  bool orientation_from_reset = true;
  Eigen::Vector4d orientation_target = Eigen::Vector4d(1, 0, 0, 0);
};

enum class ContactType { Point, Surface };
enum class PyramidKind { Inscribed, Circumscribed };

struct ContactConfig {
  std::string frame;                 // model frame (URDF link) at the contact
  ContactType type = ContactType::Point;
  double mu = 0.7;                   // Coulomb friction coefficient
  double f_min = 0.0;                // [N] lower bound on the normal force
  double f_max = 1000.0;             // [N] nominal normal-force cap
  PyramidKind pyramid = PyramidKind::Inscribed;  // point contacts only
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // point contacts: world normal
  double half_length = 0.0;          // [m] surface: half extent along the frame x axis
  double half_width = 0.0;           // [m] surface: half extent along the frame y axis
  // [m] surface: centre of the rectangle in the contact frame; the rectangle
  // lies in the plane z = center.z (a sole below or beside the frame origin).
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
};

// Scale a contact's normal-force cap from `from` to `to` (fractions of f_max)
// linearly over [start, start + duration] (contact transitions).
struct ContactRamp {
  std::vector<std::string> frames;   // empty = every contact
  double start = 0.0, duration = 0.0, from = 0.0, to = 1.0;
};

enum class JointPdForm { Plain, MassWeighted };

struct ComReferenceConfig {
  // Standing target: xy either the centre of the contact frames (at the move
  // start) or fixed; z = height above the mean contact height.
  bool xy_feet_center = true;
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double height = 0.70;
  // Smooth move from the CoM at `move_start` to the target. Before move_start
  // the CoM reference holds the CoM measured at reset().
  double move_start = 0.0, move_duration = 2.0;
  MoveShape move_shape = MoveShape::MinJerk;
  // Sinusoid added once t >= sin_start: amplitude * sin(2 pi f (t - sin_start)).
  double sin_amplitude = 0.0, sin_frequency = 0.5, sin_start = 0.0;
  int sin_axis = 1;  // 0 x, 1 y, 2 z
};

struct WblcConfig {
  std::string source = "wblc config";              // file name for messages
  std::map<std::string, std::string> origins;      // where each key came from (pb::config::Origins), for messages
  // The two as the reader that names a key's place in a message (Source::at).
  pb::config::Source places() const;
  std::string model_urdf;            // optional: controller model URDF ("" = the host's robot)

  JointPdForm pd_form = JointPdForm::Plain;
  GainSpec kp, kd;                   // joint level, eq. (2)

  std::string solver = "goldfarb_idnani";
  int max_iterations = 0;
  GainSpec kp_h, kd_h;               // QP feedback gains, eq. (5)
  double w_qddot = 10.0, w_force = 1.0, w_force_normal = 0.001, w_contact_acc = 100.0;
  // W_F per world axis for the tangential components; unset (< 0) = w_force.
  double w_force_x = -1.0, w_force_y = -1.0;
  // Floating-base rows of the QP input acceleration: false = 0 (the reference
  // implementation), true = the kinematic level's qdd^d there (eq. 5 as printed,
  // with qdd^d over all nv coordinates: the CoM feed-forward reaches the QP).
  bool floating_base_feedforward = false;
  // W_F pulls the contact forces toward: false = 0 (the reference), true = an equal
  // share of M_r (pdd^d_com - g), the forces that realise the CoM reference.
  bool force_reference_com = false;
  bool torque_limits = true;

  double pinv_threshold = 1e-3;      // singular values below are treated as zero
  // false (default): eq. (4) as printed, the kinematic level uses the reference task
  // acceleration only; true: TaskConfig::kp/kd add task-space PD to it.
  bool task_feedback = false;

  // Walking (optional): the generator's `walking:` section (docs/locomotion.md)
  // and which contacts and tasks it drives (`walking_map:`, docs/wblc.md).
  bool walking = false;
  pb::locomotion::WalkingConfig walk;
  std::string walk_contacts[2];    // contact frames of the left and right foot
  std::string walk_foot_tasks[2];  // their frame_pose tasks
  std::string walk_pelvis_task;    // the base_orientation (pelvis) task

  std::vector<TaskConfig> tasks;     // hierarchy order, highest priority first
  std::vector<ContactConfig> contacts;
  std::vector<ContactRamp> ramps;
  ComReferenceConfig com;
};

// Parse YAML text. `source` names the file in messages. `plugin_keys`: top-level keys the calling
// plugin reads itself (wblc_adaptive's `adaptation`): not read here, but listed among the allowed keys
// of an "unknown key" message, which must name every key the plugin accepts.
WblcConfig parseConfig(const std::string& yaml_text, const std::string& source,
                       const std::set<std::string>& plugin_keys = {});
// The same for a document the host composed: `source` (pb::config::Source::composed) knows where each key came from.
WblcConfig parseConfig(const std::string& yaml_text, const pb::config::Source& source,
                       const std::set<std::string>& plugin_keys = {});
WblcConfig loadConfigFile(const std::string& path);

// GainSpec -> vector in `joint_names` order; unknown joint names throw
// ConfigError "PLACE: KEY.<joint>: not a joint of the model" (source.at).
Eigen::VectorXd resolveGains(const GainSpec& g, const std::vector<std::string>& joint_names,
                             const pb::config::Source& source, const std::string& key);
Eigen::VectorXd resolveGains(const GainSpec& g, const std::vector<std::string>& joint_names,
                             const std::string& source, const std::string& key);

}  // namespace pb::wblc
