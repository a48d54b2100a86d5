// The task kinds (one table for the config parser and the factory), the
// orientation error and the frame-pose task base.
#include "pushbench/wblc/task.hpp"

#include <pushbench/sdk/config.hpp>

namespace pb::wblc {

namespace pm = pb::model;

namespace {

using Make = std::unique_ptr<Task> (*)(const TaskConfig&, const pm::Model&, int frame_id);

struct Entry {
  TaskKind kind;
  Make make;
};

template <class T>
void setPoseHold(T& task, const TaskConfig& c) {
  const Eigen::Vector4d& o = c.orientation_target;
  task.holdReference().rot = Eigen::Quaterniond(o[0], o[1], o[2], o[3]);
  task.holdReference().pos = c.position_target;
  task.hold_orientation = c.orientation_from_reset;
  task.hold_position = c.position_from_reset;
}

std::unique_ptr<Task> makeOrientation(const TaskConfig& c, const pm::Model& m, int frame_id) {
  auto t = std::make_unique<TaskFrameOrientation>(c.name, frame_id, m.nv);
  setPoseHold(*t, c);
  t->kp = c.kp.head<3>();
  t->kd = c.kd.head<3>();
  return t;
}

const std::vector<Entry>& entries() {
  static const std::vector<Entry> e = {
      {{"com", false, TaskTarget::None, 3},
       [](const TaskConfig& c, const pm::Model&, int) -> std::unique_ptr<Task> {
         auto t = std::make_unique<TaskCom>(c.name);
         t->kp = c.kp.head<3>();
         t->kd = c.kd.head<3>();
         return t;
       }},
      {{"base_orientation", false, TaskTarget::Orientation, 3},
       [](const TaskConfig& c, const pm::Model& m, int) { return makeOrientation(c, m, m.frameId(m.body_names[0])); }},
      {{"frame_position", true, TaskTarget::Position, 3},
       [](const TaskConfig& c, const pm::Model& m, int frame_id) -> std::unique_ptr<Task> {
         auto t = std::make_unique<TaskFramePosition>(c.name, frame_id, m.nv);
         t->holdReference().pos = c.position_target;
         t->hold_from_reset = c.position_from_reset;
         t->kp = c.kp.head<3>();
         t->kd = c.kd.head<3>();
         return t;
       }},
      {{"frame_orientation", true, TaskTarget::Orientation, 3}, &makeOrientation},
      {{"frame_pose", true, TaskTarget::Pose, 6},
       [](const TaskConfig& c, const pm::Model& m, int frame_id) -> std::unique_ptr<Task> {
         auto t = std::make_unique<TaskFramePose>(c.name, frame_id, m.nv);
         setPoseHold(*t, c);
         t->kp = c.kp;
         t->kd = c.kd;
         return t;
       }},
      {{"joint_posture", false, TaskTarget::Joints, 0},
       [](const TaskConfig& c, const pm::Model& m, int) -> std::unique_ptr<Task> {
         return std::make_unique<TaskJointPosture>(c.name, m.nj);  // gains and targets: makeTask
       }},
      {{"angular_momentum", false, TaskTarget::None, 3},
       [](const TaskConfig& c, const pm::Model&, int) -> std::unique_ptr<Task> {
         auto t = std::make_unique<TaskAngularMomentum>(c.name);
         t->kd = c.kd.head<3>();
         return t;
       }},
  };
  return e;
}

}  // namespace

const std::vector<TaskKind>& taskKinds() {
  static const std::vector<TaskKind> k = [] {
    std::vector<TaskKind> r;
    for (const Entry& e : entries()) r.push_back(e.kind);
    return r;
  }();
  return k;
}

const TaskKind* findTaskKind(const std::string& name) {
  for (const TaskKind& k : taskKinds())
    if (name == k.name) return &k;
  return nullptr;
}

std::unique_ptr<Task> makeTask(const TaskConfig& c, const pm::Model& model, const pb::config::Source& source, int index) {
  const std::string key = "tasks." + std::to_string(index);
  const Entry* entry = nullptr;
  for (const Entry& e : entries())
    if (c.type == e.kind.name) entry = &e;
  if (!entry) throw ConfigError(source.at(key + ".type") + ": unknown task type '" + c.type + "'");
  int frame_id = -1;
  if (entry->kind.needs_frame) {
    frame_id = model.frameId(c.frame);
    if (frame_id < 0) throw ConfigError(source.at(key + ".frame") + ": '" + c.frame + "' is not a frame of the model");
  }
  std::unique_ptr<Task> task = entry->make(c, model, frame_id);
  if (auto* p = dynamic_cast<TaskJointPosture*>(task.get())) {
    p->kp = resolveGains(c.posture_kp, model.joint_names, source, key + ".kp");
    p->kd = resolveGains(c.posture_kd, model.joint_names, source, key + ".kd");
    for (const auto& [name, value] : c.posture_target) {
      const int j = model.jointId(name);
      if (j < 0) throw ConfigError(source.at(key + ".target." + name) + ": not a joint of the model");
      p->ref_pos[j] = value;
      p->given[static_cast<std::size_t>(j)] = 1;
    }
  }
  return task;
}

Eigen::Vector3d orientationError(const Eigen::Quaterniond& ref, const Eigen::Quaterniond& now) {
  Eigen::Quaterniond qe = ref * now.conjugate();
  if (qe.w() < 0) qe.coeffs() *= -1.0;
  const Eigen::AngleAxisd aa(qe);
  return aa.angle() * aa.axis();
}

PoseTask::PoseTask(std::string name, int dim, int frame_id, int nv)
    : Task(std::move(name), dim), frame_id_(frame_id), J6_(pm::Matrix6Xd::Zero(6, nv)) {}

void PoseTask::hold(const pm::Model& model, pm::Data& data, const Eigen::VectorXd&) {
  const Eigen::Isometry3d X = pm::framePlacement(model, data, frame_id_);
  if (hold_orientation) hold_.rot = Eigen::Quaterniond(X.rotation());
  if (hold_position) hold_.pos = X.translation();
}

}  // namespace pb::wblc
