// pb_model timings for Draco2 and Valkyrie, with DART 6.12 timed on the same
// quantities in the same run when it is available (docs/model.md, "Speed").
// Run:  build/bench/model/bench_model --benchmark_repetitions=15
//       --benchmark_report_aggregates_only=true   (one command line)
#include <benchmark/benchmark.h>
#include <pushbench/model/model.hpp>

#ifdef PUSHBENCH_BENCH_DART
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#endif

#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>

using namespace pb::model;

namespace {

struct Robot {
  std::string name, path;
  std::vector<std::string> point_frames;  // point contacts: 3-D Jacobians
  std::vector<std::string> surface_frames;  // surface contacts: 6-D Jacobians
};

struct Setup {
  Model model;
  std::unique_ptr<Data> data;
  Eigen::VectorXd q, v;
  std::vector<int> bodies;                  // point contacts: body + point
  std::vector<Eigen::Vector3d> points;
  std::vector<int> frames;                  // surface contacts
  Matrix3Xd Jp;
  Matrix6Xd J6;

  explicit Setup(const Robot& r) : model(buildModelFromUrdfFile(r.path)) {
    data = std::make_unique<Data>(model);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-0.5, 0.5);
    q = model.neutral();
    q.head<3>() << 0.05, -0.02, 0.9;
    q.segment<4>(3) = Eigen::Vector4d(0.99, 0.02, -0.05, 0.1).normalized();
    for (int j = 0; j < model.nj; ++j) q[7 + j] = U(rng);
    v.resize(model.nv);
    for (int i = 0; i < model.nv; ++i) v[i] = U(rng);
    for (const std::string& f : r.point_frames) {
      const int id = model.frameId(f);
      if (id < 0) throw std::runtime_error(r.name + ": no frame " + f);
      bodies.push_back(model.frames[id].body);
      points.push_back(model.frames[id].placement.translation());
    }
    for (const std::string& f : r.surface_frames) {
      const int id = model.frameId(f);
      if (id < 0) throw std::runtime_error(r.name + ": no frame " + f);
      frames.push_back(id);
    }
    Jp.resize(3, model.nv);
    J6.resize(6, model.nv);
  }
  // A slightly different state every iteration so that nothing is reused.
  void wiggle() { q[7] = -q[7]; }
};

void contacts(Setup& s) {
  for (std::size_t c = 0; c < s.bodies.size(); ++c) {
    pointJacobian(s.model, *s.data, s.bodies[c], s.points[c], s.Jp);
    benchmark::DoNotOptimize(s.Jp.data());
    benchmark::DoNotOptimize(pointJdotV(s.model, *s.data, s.bodies[c], s.points[c]));
  }
  for (int f : s.frames) {
    frameJacobian(s.model, *s.data, f, s.J6);
    benchmark::DoNotOptimize(s.J6.data());
    benchmark::DoNotOptimize(frameJdotV(s.model, *s.data, f));
  }
}

void registerOurs(const Robot& r, std::shared_ptr<Setup> s) {
  const std::string p = r.name + "/pb_model/";
  benchmark::RegisterBenchmark((p + "forwardKinematics").c_str(), [s](benchmark::State& st) {
    for (auto _ : st) { s->wiggle(); forwardKinematics(s->model, *s->data, s->q, s->v); }
  });
  benchmark::RegisterBenchmark((p + "crba(+poses)").c_str(), [s](benchmark::State& st) {
    for (auto _ : st) { s->wiggle(); benchmark::DoNotOptimize(crba(s->model, *s->data, s->q).data()); }
  });
  benchmark::RegisterBenchmark((p + "rnea(nonLinearEffects,+FK)").c_str(), [s](benchmark::State& st) {
    for (auto _ : st) { s->wiggle(); benchmark::DoNotOptimize(nonLinearEffects(s->model, *s->data, s->q, s->v).data()); }
  });
  benchmark::RegisterBenchmark((p + "contactJacobians+JdotV(after FK)").c_str(), [s](benchmark::State& st) {
    forwardKinematics(s->model, *s->data, s->q, s->v);
    for (auto _ : st) contacts(*s);
  });
  benchmark::RegisterBenchmark((p + "centroidal(CoM+A_G+H_G, after FK)").c_str(), [s](benchmark::State& st) {
    forwardKinematics(s->model, *s->data, s->q, s->v);
    for (auto _ : st) {
      centerOfMass(s->model, *s->data);
      centroidalMomentum(s->model, *s->data);
      centroidalMomentumDerivativeWrtQ(s->model, *s->data, s->q, s->v);
      benchmark::DoNotOptimize(s->data->H_G.data());
    }
  });
  benchmark::RegisterBenchmark((p + "centerOfMass(after FK)").c_str(), [s](benchmark::State& st) {
    forwardKinematics(s->model, *s->data, s->q, s->v);
    for (auto _ : st) { centerOfMass(s->model, *s->data); benchmark::DoNotOptimize(s->data->J_com.data()); }
  });
  benchmark::RegisterBenchmark((p + "centroidalMomentum(A_G,Adot_G v; after FK)").c_str(), [s](benchmark::State& st) {
    forwardKinematics(s->model, *s->data, s->q, s->v);
    for (auto _ : st) { centroidalMomentum(s->model, *s->data); benchmark::DoNotOptimize(s->data->A_G.data()); }
  });
  benchmark::RegisterBenchmark((p + "H_G(after centroidalMomentum)").c_str(), [s](benchmark::State& st) {
    forwardKinematics(s->model, *s->data, s->q, s->v);
    centroidalMomentum(s->model, *s->data);
    for (auto _ : st) {
      centroidalMomentumDerivativeWrtQ(s->model, *s->data, s->q, s->v);
      benchmark::DoNotOptimize(s->data->H_G.data());
    }
  });
  benchmark::RegisterBenchmark((p + "tick(all)").c_str(), [s](benchmark::State& st) {
    Model& m = s->model;
    Data& d = *s->data;
    for (auto _ : st) {
      s->wiggle();
      forwardKinematics(m, d, s->q, s->v);
      crba(m, d, s->q);
      nonLinearEffects(m, d, s->q, s->v);
      contacts(*s);
      centerOfMass(m, d);
      centroidalMomentum(m, d);
      centroidalMomentumDerivativeWrtQ(m, d, s->q, s->v);
      benchmark::DoNotOptimize(d.H_G.data());
      benchmark::DoNotOptimize(d.M.data());
    }
  });
}

#ifdef PUSHBENCH_BENCH_DART
struct DartSetup {
  dart::dynamics::SkeletonPtr skel;
  Eigen::VectorXd q, dq;
  std::vector<dart::dynamics::BodyNode*> point_nodes, surface_nodes;
  std::vector<Eigen::Vector3d> offsets;
  explicit DartSetup(const Robot& r, const Setup& ours) {
    dart::utils::DartLoader::Options opt(nullptr, dart::utils::DartLoader::RootJointType::FLOATING,
                                         dart::dynamics::Inertia(0.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()));
    dart::utils::DartLoader loader(opt);
    std::ostringstream sink;
    std::streambuf* old = std::cerr.rdbuf(sink.rdbuf());
    skel = loader.parseSkeleton(dart::common::Uri::createFromPath(r.path));
    std::cerr.rdbuf(old);
    if (!skel) throw std::runtime_error("DART could not load " + r.path);
    skel->setGravity(ours.model.gravity);
    q = Eigen::VectorXd::Zero(skel->getNumDofs());
    dq = Eigen::VectorXd::Constant(skel->getNumDofs(), 0.3);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(ours.q[3], ours.q[4], ours.q[5], ours.q[6]).toRotationMatrix();
    T.translation() = ours.q.head<3>();
    q.head<6>() = dart::dynamics::FreeJoint::convertToPositions(T);
    for (int j = 0; j < ours.model.nj; ++j)
      q[skel->getJoint(ours.model.joint_names[j])->getIndexInSkeleton(0)] = ours.q[7 + j];
    for (const std::string& f : r.point_frames) {
      // The contact point as an offset in its parent body node (DART keeps welded links).
      point_nodes.push_back(skel->getBodyNode(f));
      offsets.push_back(Eigen::Vector3d::Zero());
    }
    for (const std::string& f : r.surface_frames) surface_nodes.push_back(skel->getBodyNode(f));
  }
  void wiggle() {
    q[6] = -q[6];
    skel->setPositions(q);
    skel->setVelocities(dq);
  }
};

void registerDart(const Robot& r, std::shared_ptr<DartSetup> s) {
  const std::string p = r.name + "/dart/";
  benchmark::RegisterBenchmark((p + "forwardKinematics").c_str(), [s](benchmark::State& st) {
    for (auto _ : st) { s->wiggle(); s->skel->computeForwardKinematics(true, true, true); }
  });
  benchmark::RegisterBenchmark((p + "massMatrix(+poses)").c_str(), [s](benchmark::State& st) {
    for (auto _ : st) { s->wiggle(); benchmark::DoNotOptimize(s->skel->getMassMatrix().data()); }
  });
  benchmark::RegisterBenchmark((p + "coriolisAndGravity(+FK)").c_str(), [s](benchmark::State& st) {
    for (auto _ : st) { s->wiggle(); benchmark::DoNotOptimize(s->skel->getCoriolisAndGravityForces().data()); }
  });
  auto contactsDart = [](DartSetup& d) {
    for (std::size_t c = 0; c < d.point_nodes.size(); ++c) {
      benchmark::DoNotOptimize(d.skel->getLinearJacobian(d.point_nodes[c], d.offsets[c]).data());
      benchmark::DoNotOptimize(
          (d.skel->getJacobianClassicDeriv(d.point_nodes[c], d.offsets[c], dart::dynamics::Frame::World()) * d.dq).eval());
    }
    for (auto* bn : d.surface_nodes) {
      benchmark::DoNotOptimize(d.skel->getWorldJacobian(bn).data());
      benchmark::DoNotOptimize((d.skel->getJacobianClassicDeriv(bn, dart::dynamics::Frame::World()) * d.dq).eval());
    }
  };
  benchmark::RegisterBenchmark((p + "contactJacobians+JdotV(after FK)").c_str(), [s, contactsDart](benchmark::State& st) {
    s->wiggle();
    s->skel->computeForwardKinematics(true, true, true);
    for (auto _ : st) contactsDart(*s);
  });
  benchmark::RegisterBenchmark((p + "tick(no centroidal: DART has no A_G/H_G)").c_str(), [s, contactsDart](benchmark::State& st) {
    for (auto _ : st) {
      s->wiggle();
      benchmark::DoNotOptimize(s->skel->getMassMatrix().data());
      benchmark::DoNotOptimize(s->skel->getCoriolisAndGravityForces().data());
      contactsDart(*s);
      benchmark::DoNotOptimize(s->skel->getCOM());
      benchmark::DoNotOptimize(s->skel->getCOMLinearJacobian().data());
      benchmark::DoNotOptimize(s->skel->getCOMLinearJacobianDeriv().data());
    }
  });
}
#endif

}  // namespace

int main(int argc, char** argv) {
  const std::string src = PB_SOURCE_DIR;
  const std::vector<Robot> robots{
      {"Draco2", src + "/robots/draco2/draco2.urdf", {"lFootFront", "lFootBack", "rFootFront", "rFootBack"}, {}},
      {"Valkyrie", src + "/robots/valkyrie/valkyrie.urdf", {}, {"leftCOP_Frame", "rightCOP_Frame"}}};
  for (const Robot& r : robots) {
    auto s = std::make_shared<Setup>(r);
    registerOurs(r, s);
#ifdef PUSHBENCH_BENCH_DART
    registerDart(r, std::make_shared<DartSetup>(r, *s));
#endif
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
