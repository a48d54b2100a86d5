// pb_walking_plan: prints the walking reference of a `walking:` configuration
// for a robot standing with its feet centred at (x, y) with heading yaw (the
// Valkyrie start of the paper's Section 4.3.2 by default), tracked perfectly.
//
//   pb_walking_plan [CONFIG.yaml] [--centre X Y] [--yaw RAD] [--csv DT]
//
// Without --csv: footsteps, VRPs and end-of-step DCMs (plan frame), the phase
// timeline and the final state. With --csv: one line per DT seconds of the
// per-tick reference. Bad input: one line on stderr, exit status 2.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <pushbench/locomotion/locomotion.hpp>
#include <sstream>
#include <string>

namespace loco = pb::locomotion;

namespace {

[[noreturn]] void die(const std::string& msg) {
  std::fprintf(stderr, "pb_walking_plan: %s\n", msg.c_str());
  std::exit(2);
}

double number(const char* s, const char* what) {
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0' || !std::isfinite(v)) die(std::string(what) + ": '" + s + "' is not a number");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  std::string config;
  double cx = 0.5207, cy = 0.5121, yaw = M_PI / 6, csv_dt = 0.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--centre" && i + 2 < argc) {
      cx = number(argv[i + 1], "--centre");
      cy = number(argv[i + 2], "--centre");
      i += 2;
    } else if (a == "--yaw" && i + 1 < argc) {
      yaw = number(argv[++i], "--yaw");
    } else if (a == "--csv" && i + 1 < argc) {
      csv_dt = number(argv[++i], "--csv");
      if (!(csv_dt >= 1e-4 && csv_dt <= 1.0)) die("--csv: period must lie in [1e-4, 1] s");
    } else if (!a.empty() && a[0] != '-' && config.empty()) {
      config = a;
    } else {
      die("unknown or incomplete argument '" + a + "' (usage: pb_walking_plan [CONFIG.yaml] [--centre X Y] [--yaw RAD] [--csv DT])");
    }
  }
  loco::WalkingConfig cfg;
  try {
    if (!config.empty()) {
      std::ifstream f(config);
      if (!f) die(config + ": cannot open");
      std::stringstream ss;
      ss << f.rdbuf();
      cfg = loco::parseWalkingConfigText(ss.str(), config);
    }
  } catch (const loco::WalkingConfigError& e) {
    die(e.what());
  }
  loco::WalkingGenerator gen(cfg);

  // Standing start: contact frames at z = 0, the CoM com_height above their centre.
  loco::WalkingInput in = loco::standingInput(Eigen::Vector3d(cx, cy, 0.0), yaw, cfg.width, cfg.com_height);

  const double dt = 1e-3;
  const double t_end = cfg.start_time + 30.0 * (cfg.t_ss + cfg.t_ds) * (cfg.steps + 2) + 30.0;
  if (csv_dt > 0.0) std::printf("t,phase,step,com_x,com_y,com_z,com_vx,com_vy,com_vz,com_ax,com_ay,com_az,dcm_x,dcm_y,dcm_z,"
                                "lf_x,lf_y,lf_z,rf_x,rf_y,rf_z,lf_cap,rf_cap,lf_wc,rf_wc\n");
  const long every = csv_dt > 0.0 ? std::lround(csv_dt / dt) : 0;
  loco::Phase last = loco::Phase::kInitialStand;
  bool printed_plan = false;
  for (long k = 0; dt * static_cast<double>(k) < t_end; ++k) {
    if (k > 0) in = loco::trackedInput(dt * static_cast<double>(k), gen.reference());
    const loco::WalkingReference& r = gen.update(in);
    if (csv_dt > 0.0) {
      if (k % every == 0)
        std::printf("%.4f,%d,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.1f,%.1f,%.4g,%.4g\n",
                    r.time, static_cast<int>(r.phase), r.step, r.com.pos.x(), r.com.pos.y(), r.com.pos.z(), r.com.vel.x(),
                    r.com.vel.y(), r.com.vel.z(), r.com.acc.x(), r.com.acc.y(), r.com.acc.z(), r.dcm.pos.x(), r.dcm.pos.y(),
                    r.dcm.pos.z(), r.foot[0].pos.x(), r.foot[0].pos.y(), r.foot[0].pos.z(), r.foot[1].pos.x(),
                    r.foot[1].pos.y(), r.foot[1].pos.z(), r.foot[0].normal_force_cap, r.foot[1].normal_force_cap,
                    r.foot[0].contact_weight, r.foot[1].contact_weight);
    } else {
      if (!printed_plan && r.step == 0) {
        printed_plan = true;
        const auto& f = gen.planFrame();
        const auto& plan = gen.dcmPlan();
        const Eigen::Quaterniond inv = loco::yawRotation(-f.yaw);
        auto local = [&](const Eigen::Vector3d& w) { return Eigen::Vector3d(inv * (w - f.origin)); };
        std::printf("b = %.5f s, settle = %.4f s, plan = %.4f s (from t = %.3f s)\n", gen.timeConstant(),
                    plan.timing().settle, plan.duration(), gen.planStartTime());
        std::printf("plan frame: origin (%.4f, %.4f, %.4f) m, yaw %.4f rad\n", f.origin.x(), f.origin.y(), f.origin.z(), f.yaw);
        std::printf("footsteps (world x, y | plan x, y):\n");
        for (std::size_t i = 0; i < gen.footsteps().size(); ++i) {
          const auto& s = gen.footsteps()[i];
          const Eigen::Vector3d l = local(s.pose.position);
          std::printf("  %zu %-5s %8.4f %8.4f | %7.4f %7.4f\n", i, s.side == loco::kLeft ? "left" : "right",
                      s.pose.position.x(), s.pose.position.y(), l.x(), l.y());
        }
        std::printf("VRP intervals (plan frame; T, r, xi_eos):\n");
        for (int i = 0; i < plan.intervalCount(); ++i) {
          const Eigen::Vector3d rv = local(plan.vrp(i)), e = local(plan.endOfStep(i));
          std::printf("  %d  T %.3f  r (%7.4f, %7.4f)  xi_eos (%7.4f, %7.4f)\n", i, plan.intervalDuration(i), rv.x(), rv.y(),
                      e.x(), e.y());
        }
        std::printf("phases:\n  %8.3f %s\n", 0.0, loco::phaseName(loco::Phase::kInitialStand));
      }
      if (r.phase != last) {
        std::printf("  %8.3f %s", r.time, loco::phaseName(r.phase));
        if (r.swing_side >= 0) std::printf(" (%s, step %d)", r.swing_side == loco::kLeft ? "left" : "right", r.step);
        std::printf("\n");
        last = r.phase;
      }
      if (r.phase == loco::Phase::kFinalStand) {
        std::printf("final CoM (%.4f, %.4f, %.4f) m, feet centre (%.4f, %.4f, %.4f) m\n", r.com.pos.x(), r.com.pos.y(),
                    r.com.pos.z(), 0.5 * (r.foot[0].pos.x() + r.foot[1].pos.x()), 0.5 * (r.foot[0].pos.y() + r.foot[1].pos.y()),
                    0.5 * (r.foot[0].pos.z() + r.foot[1].pos.z()));
        break;
      }
    }
    if (csv_dt > 0.0 && r.phase == loco::Phase::kFinalStand && r.phase_time > 1.0) break;
  }
  return 0;
}
