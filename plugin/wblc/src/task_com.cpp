// CoM position task.
#include "pushbench/wblc/task.hpp"

namespace pb::wblc {

void TaskCom::hold(const pb::model::Model&, pb::model::Data& data, const Eigen::VectorXd&) { hold_.pos = data.com; }

void TaskCom::update(double t, const pb::model::Model&, pb::model::Data& data, const Eigen::VectorXd&,
                     const Eigen::VectorXd&, TaskState& out) {
  sample(t);
  out.J = data.J_com;
  out.Jdot_v = data.dJcom_v;
  out.error = ref_.pos - data.com;
  out.xd_ref = ref_.vel;
  const Eigen::Vector3d e = ref_.pos - data.com, ve = ref_.vel - data.vcom;
  command(ref_.acc, kp, e, kd, ve, out);
}

}  // namespace pb::wblc
