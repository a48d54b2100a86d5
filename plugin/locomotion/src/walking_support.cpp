// The support schedule of a previewed walk and its LIP bound problem (walking_support.hpp).
#include <cmath>
#include <pushbench/locomotion/walking_support.hpp>
#include <stdexcept>
#include <string>

namespace pb::locomotion {

long firstTickAtOrAfter(double t, double dt) {
  // The host's window test allows 1e-9 s of rounding at an edge (scenario.cpp, disturbanceScale).
  return static_cast<long>(std::ceil((t - 1e-9) / dt));
}

WalkPreview previewWalk(const WalkingConfig& cfg, double gravity, const WalkingInput& first, double dt, double until,
                        double after_final) {
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("walk preview: dt must be positive");
  WalkingGenerator gen(cfg, gravity);
  WalkPreview out;
  out.dt = dt;
  out.walk_start = out.final_stand = NAN;
  const double t_max = std::max(until, after_final + cfg.start_time + 30.0 * (cfg.t_ss + cfg.t_ds) * (cfg.steps + 2) + 30.0);
  for (long k = 0; dt * static_cast<double>(k) <= t_max; ++k) {
    const double t = dt * static_cast<double>(k);
    WalkingInput in = k == 0 ? first : trackedInput(t, gen.reference());
    in.time = t;
    const WalkingReference& r = gen.update(in);
    WalkPreviewTick tick;
    tick.t = t;
    for (Side s : {kLeft, kRight}) {
      tick.contact[s] = r.foot[s].in_contact;
      tick.foot_pos[s] = r.foot[s].pos;
      tick.foot_quat[s] = r.foot[s].quat;
    }
    tick.com_pos = r.com.pos;
    tick.com_vel = r.com.vel;
    out.ticks.push_back(tick);
    if (std::isnan(out.walk_start) && r.phase != Phase::kInitialStand) {
      out.walk_start = t;
      out.frame = gen.planFrame();
    }
    if (std::isnan(out.final_stand) && r.phase == Phase::kFinalStand) out.final_stand = t;
    if (!std::isnan(out.final_stand) && t >= until && t >= out.final_stand + after_final) return out;
  }
  throw WalkingConfigError("walking: the previewed walk never reached its final stand");
}

namespace {

// Plan-frame geometry of a tick: the sole rectangle of each foot.
struct TickSoles {
  SoleRectangle rect[2];
};

TickSoles planSoles(const WalkPreviewTick& k, const PlanFrame& f, const SoleGeometry sole[2]) {
  const Eigen::Rotation2Dd to_plan(-f.yaw);
  TickSoles out;
  for (Side s : {kLeft, kRight}) {
    const Eigen::Quaterniond q(k.foot_quat[s](0), k.foot_quat[s](1), k.foot_quat[s](2), k.foot_quat[s](3));
    const Eigen::Vector3d c = k.foot_pos[s] + q * sole[s].center, ax = q * Eigen::Vector3d::UnitX();
    SoleRectangle& r = out.rect[s];
    r.centre = to_plan * Eigen::Vector2d(c.x() - f.origin.x(), c.y() - f.origin.y());
    r.yaw = std::atan2(ax.y(), ax.x()) - f.yaw;
    r.half_length = sole[s].half_length;
    r.half_width = sole[s].half_width;
  }
  return out;
}

bool sameRect(const SoleRectangle& a, const SoleRectangle& b) { return a.centre == b.centre && a.yaw == b.yaw; }

}  // namespace

LipBoundProblem walkingBoundProblem(const WalkPreview& preview, const WalkingConfig& cfg, const WalkingBoundOptions& o) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("LIP bound: " + what); };
  if (std::isnan(preview.walk_start) || std::isnan(preview.final_stand)) bad("the preview holds no complete walk");
  if (!(o.push_t1 > o.push_t0)) bad("the push window must have t1 > t0");
  if (!(o.tail >= 0) || !std::isfinite(o.tail)) bad("tail must be >= 0");
  const double dt = preview.dt;
  const long ka = firstTickAtOrAfter(o.push_t0, dt), kb = firstTickAtOrAfter(o.push_t1, dt);
  if (ka < 0) bad("the push window starts before time 0");
  if (kb <= ka) bad("the push window holds no tick");
  const long kw = std::lround(preview.walk_start / dt), kf = std::lround(preview.final_stand / dt);
  const long k0 = o.knowledge == PushKnowledge::kCausal ? ka : std::min(kw, ka);
  const long k1 = std::max(kf, kb) + std::lround(o.tail / dt);
  if (k1 > static_cast<long>(preview.ticks.size())) bad("the preview ends before the horizon (" + std::to_string(k1 * dt) + " s)");

  const PlanFrame& f = preview.frame;
  const Eigen::Rotation2Dd to_plan(-f.yaw);
  LipBoundProblem p;
  p.mass = o.mass;
  p.gravity = o.gravity;
  p.height = cfg.com_height - 0.5 * (o.sole[kLeft].center.z() + o.sole[kRight].center.z());
  p.direction = to_plan * o.direction;
  p.push_t0 = static_cast<double>(ka) * dt;
  p.push_t1 = static_cast<double>(kb) * dt;
  p.dt = o.lp_dt;
  const WalkPreviewTick& start = preview.ticks[static_cast<std::size_t>(k0)];
  p.com0 = to_plan * Eigen::Vector2d(start.com_pos.x() - f.origin.x(), start.com_pos.y() - f.origin.y());
  p.vel0 = to_plan * start.com_vel.head<2>();

  // One interval per run of ticks with the same feet in contact at the same places.
  int last_contact[2] = {-1, -1};
  TickSoles last{};
  for (long k = k0; k < k1; ++k) {
    const WalkPreviewTick& tick = preview.ticks[static_cast<std::size_t>(k)];
    const TickSoles soles = planSoles(tick, f, o.sole);
    bool same = !p.support.empty();
    for (Side s : {kLeft, kRight})
      same = same && tick.contact[s] == last_contact[s] && (!tick.contact[s] || sameRect(soles.rect[s], last.rect[s]));
    if (!same) {
      SupportInterval iv;
      iv.t0 = static_cast<double>(k) * dt;
      for (Side s : {kLeft, kRight})
        if (tick.contact[s]) iv.soles.push_back(soles.rect[s]);
      if (iv.soles.empty()) bad("no foot in contact at t = " + std::to_string(iv.t0) + " s");
      p.support.push_back(iv);
    }
    SupportInterval& iv = p.support.back();
    iv.t1 = static_cast<double>(k + 1) * dt;
    // The band between the sole centres (left is the +y side of the plan frame); a
    // swing foot counts where its reference is on that tick.
    iv.lateral_max = std::min(same ? iv.lateral_max : INFINITY, soles.rect[kLeft].centre.y());
    iv.lateral_min = std::max(same ? iv.lateral_min : -INFINITY, soles.rect[kRight].centre.y());
    for (Side s : {kLeft, kRight}) last_contact[s] = tick.contact[s];
    last = soles;
  }
  for (const SupportInterval& iv : p.support)
    if (iv.lateral_min > iv.lateral_max)
      bad("the right sole centre is left of the left one at t = " + std::to_string(iv.t0) + " s");
  return p;
}

}  // namespace pb::locomotion
