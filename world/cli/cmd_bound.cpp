// `pushbench bound SCENARIO` (docs/cli.md "bound"): the largest constant push
// the linear inverted pendulum survives on the scenario's planned footholds and
// timing, from both sides, with the push known at its start or in advance
// (pb_lip_bound, docs/locomotion.md "The LIP bound").
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <pushbench/locomotion/orientation.hpp>
#include <pushbench/locomotion/walking_support.hpp>
#include <pushbench/model/model.hpp>
#include <pushbench/sdk/config.hpp>
#include <pushbench/wblc/config.hpp>
#include <stdexcept>

#include "commands.hpp"
#include "pushbench/host/batch/compare.hpp"
#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/util/format.hpp"
#include "pushbench/host/scenario/scenario.hpp"

namespace pb::cli {

namespace {

namespace loco = pb::locomotion;
using pb::host::UsageError;

struct BoundArgs {
  std::string scenario, controller = "wblc_fixed", direction, window, csv;
  std::vector<std::string> sets;
  double dt = 0.01, tail = 1.0;
};

// --direction: x, +x, -x, y, +y, -y or X,Y (world, horizontal).
Eigen::Vector2d parseDirection(const std::string& text) {
  const std::string t = text.size() == 1 ? "+" + text : text;
  if (t == "+x") return {1, 0};
  if (t == "-x") return {-1, 0};
  if (t == "+y") return {0, 1};
  if (t == "-y") return {0, -1};
  const std::vector<std::string> c = pb::host::splitValues(text);
  Eigen::Vector2d d;
  for (std::size_t i = 0; i < 2 && c.size() == 2; ++i) {
    char* end = nullptr;
    d[static_cast<Eigen::Index>(i)] = std::strtod(c[i].c_str(), &end);
    if (c[i].empty() || *end || !std::isfinite(d[static_cast<Eigen::Index>(i)]))
      throw UsageError("--direction: '" + text + "' is not x, -x, y, -y or X,Y");
  }
  if (c.size() != 2) throw UsageError("--direction: '" + text + "' is not x, -x, y, -y or X,Y");
  if (!(d.norm() > 0)) throw UsageError("--direction: must not be zero");
  return d.normalized();
}

// --window T0,T1.
void parseWindow(const std::string& text, double& t0, double& t1) {
  const std::vector<std::string> c = pb::host::splitValues(text);
  double v[2];
  for (std::size_t i = 0; i < 2 && c.size() == 2; ++i) {
    char* end = nullptr;
    v[i] = std::strtod(c[i].c_str(), &end);
    if (c[i].empty() || *end || !std::isfinite(v[i])) throw UsageError("--window: '" + text + "' is not T0,T1");
  }
  if (c.size() != 2) throw UsageError("--window: '" + text + "' is not T0,T1");
  if (!(v[0] >= 0 && v[1] > v[0])) throw UsageError("--window: needs 0 <= T0 < T1");
  t0 = v[0];
  t1 = v[1];
}

// The first scripted push with a horizontal force: the default direction and window.
const pb::host::Disturbance* scriptedPush(const pb::host::Scenario& sc) {
  for (const pb::host::Disturbance& d : sc.disturbances)
    if (d.force.head<2>().norm() > 0) return &d;
  return nullptr;
}

// The WBLC sections the bound reads (contacts, the walking plan and its map, and
// the tasks and ik keys they are checked against), parsed by the WBLC's own parser.
pb::wblc::WblcConfig walkingConfig(const pb::host::Scenario& sc, const std::string& controller) {
  const pb::host::ControllerConfig& cc = sc.configFor(controller);
  const std::string source = cc.path.empty() ? sc.file + ": controller" : cc.path;
  YAML::Node root;
  try {
    root = YAML::Load(cc.text);
  } catch (const YAML::Exception& e) {
    throw UsageError(source + ": " + e.what());
  }
  if (!root.IsMap() || !root["walking"])
    throw UsageError(sc.file + ": controller configuration for '" + controller + "' (" + source +
                     ") has no walking: section; the bound needs a walking scenario");
  YAML::Node part(YAML::NodeType::Map);
  for (const char* k : {"ik", "tasks", "contacts", "walking", "walking_map"})
    if (root[k]) part[k] = root[k];
  try {
    return pb::wblc::parseConfig(YAML::Dump(part), pb::config::Source::composed(source, cc.origins));
  } catch (const pb::wblc::ConfigError& e) {
    throw UsageError(e.what());
  }
}

const pb::wblc::ContactConfig& contactOf(const pb::wblc::WblcConfig& cfg, const std::string& frame, const std::string& source) {
  for (const auto& c : cfg.contacts)
    if (c.frame == frame) {
      if (c.type != pb::wblc::ContactType::Surface)
        throw UsageError(source + ": contacts: '" + frame + "' is not a surface contact; the bound needs its sole rectangle");
      return c;
    }
  throw UsageError(source + ": walking_map.contacts: '" + frame + "' is not a configured contact");
}

// The robot at the scenario's initial pose: contact frames and CoM, as the walk's first input.
loco::WalkingInput initialInput(const pb::host::Scenario& sc, const pb::model::Model& m, const std::string frames[2]) {
  Eigen::VectorXd q = m.neutral();
  q.head<3>() = sc.base_position;
  q.segment<4>(3) = loco::toWxyz(sc.base_orientation.normalized());
  for (const auto& [name, value] : sc.initial_q) {
    const int j = m.jointId(name);
    if (j < 0) throw UsageError(sc.file + ": initial.q." + name + ": not a joint of " + sc.robot);
    q[7 + j] = value;
  }
  pb::model::Data d(m);
  pb::model::forwardKinematics(m, d, q, Eigen::VectorXd::Zero(m.nv));
  pb::model::centerOfMass(m, d);
  loco::WalkingInput in;
  in.com_pos = d.com;
  in.pelvis_quat = loco::toWxyz(sc.base_orientation.normalized());
  for (int s = 0; s < 2; ++s) {
    const int f = m.frameId(frames[s]);
    if (f < 0) throw UsageError(sc.file + ": walking_map.contacts: '" + frames[s] + "' is not a frame of " + sc.robot);
    const Eigen::Isometry3d X = pb::model::framePlacement(m, d, f);
    in.foot_pos[s] = X.translation();
    in.foot_quat[s] = loco::toWxyz(Eigen::Quaterniond(X.linear()));
  }
  return in;
}

std::string newtons(const loco::LipBoundResult& r) {
  char buf[64];
  switch (r.status) {
    case loco::LipBoundStatus::kOptimal: std::snprintf(buf, sizeof buf, "%.1f N", r.force); break;
    case loco::LipBoundStatus::kAtCap: std::snprintf(buf, sizeof buf, ">= %.0f N (cap)", r.force); break;
    case loco::LipBoundStatus::kInfeasible: return "infeasible";
    case loco::LipBoundStatus::kSolverFailure: return "solver failure";
  }
  return buf;
}

int run(const BoundArgs& a) {
  if (!a.csv.empty() && std::filesystem::exists(a.csv))
    throw UsageError("--csv: '" + a.csv + "' exists; remove it or name another file");
  const pb::host::Scenario sc = pb::host::loadScenario(a.scenario, a.sets);
  const pb::host::Disturbance* push = scriptedPush(sc);
  Eigen::Vector2d dir;
  double t0 = 0, t1 = 0;
  if (!a.direction.empty()) dir = parseDirection(a.direction);
  else if (push) dir = push->force.head<2>().normalized();
  else throw UsageError(sc.file + ": no scripted horizontal push to take the direction from: give --direction");
  if (!a.window.empty()) parseWindow(a.window, t0, t1);
  else if (push) t0 = push->start, t1 = push->start + push->duration;
  else throw UsageError(sc.file + ": no scripted push to take the window from: give --window T0,T1");
  if (!(sc.physics.gravity.z() < 0) || sc.physics.gravity.head<2>().norm() > 1e-9 * std::abs(sc.physics.gravity.z()))
    throw UsageError(sc.file + ": physics.gravity: the bound needs gravity along -z");

  const pb::wblc::WblcConfig cfg = walkingConfig(sc, a.controller);
  const pb::model::Model model = pb::model::buildModelFromUrdfFile(sc.robot);
  const loco::WalkingInput first = initialInput(sc, model, cfg.walk_contacts);
  loco::WalkingBoundOptions o;
  o.mass = model.total_mass;
  o.gravity = -sc.physics.gravity.z();
  for (int s = 0; s < 2; ++s) {
    const pb::wblc::ContactConfig& c = contactOf(cfg, cfg.walk_contacts[s], cfg.source);
    o.sole[s].half_length = c.half_length;
    o.sole[s].half_width = c.half_width;
    o.sole[s].center = c.center;
  }
  o.push_t0 = t0;
  o.push_t1 = t1;
  o.lp_dt = a.dt;
  o.tail = a.tail;
  const double dt = sc.physics.control_period;
  loco::WalkPreview preview;
  try {
    preview = loco::previewWalk(cfg.walk, o.gravity, first, dt, t1 + a.tail + dt, a.tail + dt);
  } catch (const loco::WalkingConfigError& e) {
    throw UsageError(cfg.source + ": " + e.what());
  }
  if (t0 >= preview.final_stand + a.tail) throw UsageError("--window: starts after the walk has ended and settled");

  std::printf("LIP bound: %s (controller configuration of %s: %s)\n", sc.name.c_str(), a.controller.c_str(), cfg.source.c_str());
  std::printf("  walk %.3f .. %.3f s (final stand), %d swings; push on [%.3f, %.3f) s, constant, at the CoM\n",
              preview.walk_start, preview.final_stand, loco::footstepCount(cfg.walk),
              static_cast<double>(loco::firstTickAtOrAfter(t0, dt)) * dt, static_cast<double>(loco::firstTickAtOrAfter(t1, dt)) * dt);
  std::string rows, size[2];
  bool first_line = true;
  for (double sign : {1.0, -1.0}) {
    o.direction = sign * dir;
    std::string cell[2];
    for (int k = 0; k < 2; ++k) {
      o.knowledge = k == 0 ? loco::PushKnowledge::kCausal : loco::PushKnowledge::kFull;
      loco::LipBoundProblem p;
      try {
        p = loco::walkingBoundProblem(preview, cfg.walk, o);
      } catch (const std::invalid_argument& e) {
        throw UsageError(sc.file + ": " + e.what());
      }
      if (first_line && k == 0) {
        std::printf("  mass %.2f kg, CoM %.4f m above the soles (b = %.5f s), soles %.3f x %.3f m, LP interval <= %g s, tail %g s\n",
                    p.mass, p.height, std::sqrt(p.height / p.gravity), 2 * o.sole[0].half_length, 2 * o.sole[0].half_width,
                    a.dt, a.tail);
        std::printf("  %-22s %-18s %s\n", "direction (world)", "causal", "full knowledge");
        first_line = false;
      }
      const loco::LipBoundResult r = loco::maximalPush(p);
      if (r.status == loco::LipBoundStatus::kSolverFailure) throw pb::host::HostError("LIP bound: GLPK: " + r.message);
      cell[k] = newtons(r);
      size[k] = std::to_string(r.rows) + " rows x " + std::to_string(r.columns) + " columns";
      for (std::size_t i = 0; i < r.cop.size(); ++i) {
        char line[256];
        std::snprintf(line, sizeof line, "%.6f,%.6f,%s,%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.1f\n", o.direction.x() + 0.0,
                      o.direction.y() + 0.0, k == 0 ? "causal" : "full", r.t[i], r.cop[i].x(), r.cop[i].y(), r.com[i].x(), r.com[i].y(),
                      r.vel[i].x(), r.vel[i].y(), r.force);
        rows += line;
      }
    }
    char label[64];
    std::snprintf(label, sizeof label, "(%+.3f, %+.3f)", o.direction.x() + 0.0, o.direction.y() + 0.0);
    std::printf("  %-22s %-18s %s\n", label, cell[0].c_str(), cell[1].c_str());
  }
  std::printf("  LP (GLPK simplex): causal %s, full knowledge %s\n", size[0].c_str(), size[1].c_str());
  if (!a.csv.empty()) {
    std::ofstream f(a.csv);
    f << "dir_x,dir_y,knowledge,t,cop_x,cop_y,com_x,com_y,vel_x,vel_y,force\n" << rows;
    if (!f) throw pb::host::HostError(a.csv + ": cannot write");
    std::printf("  solutions (plan frame, per LP interval): %s\n", a.csv.c_str());
  }
  return kOk;
}

}  // namespace

void registerBound(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<BoundArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bound", "the largest constant push the linear inverted pendulum survives on a walk's planned footholds and timing");
  cmd->add_option("SCENARIO", a->scenario, "walking scenario file (docs/scenarios.md)")->required();
  cmd->add_option("--direction", a->direction,
                  "push direction, world, horizontal: x, -x, y, -y or X,Y; the bound is printed along it and against it "
                  "(default: the scenario's first horizontal push)")
      ->type_name("DIR");
  cmd->add_option("--window", a->window, "push window [T0, T1) in s (default: that push's window)")->type_name("T0,T1");
  cmd->add_option("--controller", a->controller,
                  "whose controller configuration holds the walking: and contacts: sections (default wblc_fixed)")
      ->type_name("NAME");
  addSetOption(*cmd, a->sets, "override a scenario key by dotted path, as for run (repeatable)");
  cmd->add_option("--dt", a->dt, "longest control interval of the piecewise-constant CoP [s]")
      ->default_val(0.01)
      ->check(CLI::Range(1e-3, 0.1));
  cmd->add_option("--tail", a->tail, "horizon kept after the later of the final stand and the push end [s]")
      ->default_val(1.0)
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--csv", a->csv,
                  "write the four optimal trajectories (CoP, CoM, CoM velocity per LP interval, plan frame) to a new file")
      ->type_name("FILE");
  cmd->footer(
      "examples:\n"
      "  pushbench bound scenarios/valkyrie_walk_push.yaml --direction -y\n"
      "  pushbench bound scenarios/valkyrie_walk.yaml --direction y --window 6.5,8.5\n"
      "\n"
      "Model and constraints: docs/locomotion.md \"The LIP bound\". exit codes: 0 ok, 2 bad input");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace pb::cli
