#include "trial/execution.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "core/log.h"

namespace orangesim::trial {
namespace {

// Steps the world while the fingers close: for close_time, or until they stop.
void waitForClosing(sim::World& world, const GraspSequence& s) {
  if (!s.finger_position) {
    world.stepFor(s.close_time);
    return;
  }
  const double dt = world.settings().time_step;
  const long close_steps = std::lround(s.close_time / dt);
  const int still_steps = std::max(1, int(std::lround(s.still_time / dt)));
  double last = s.finger_position();
  for (long i = 0, still = 0; i < close_steps && still < still_steps; ++i) {
    world.step();
    const double p = s.finger_position();
    still = std::abs(p - last) < s.still_speed * dt ? still + 1 : 0;
    last = p;
  }
}

bool touches(const sim::World& world, const GraspSequence& s) {
  for (const sim::ContactPoint& p : world.contacts(s.object_body, s.effector_body))
    if (!s.counts || s.counts(p.link_a) || s.counts(p.link_b)) return true;
  return false;
}

}  // namespace

Execution executeGrasp(sim::World& world, const sim::Body& object, const GraspSequence& s) {
  Execution e;
  const Eigen::Vector3d before = object.linkPose(-1).translation();
  s.close();
  waitForClosing(world, s);
  e.closing.touching = touches(world, s);
  e.closing.pushed = (object.linkPose(-1).translation() - before).norm();
  if (s.after_close) {
    if (std::optional<Verdict> v = s.after_close(e.closing)) {
      e.verdict = *v;
      return e;
    }
  }
  s.lift();
  e.lifted = true;
  e.verdict = s.judge();
  return e;
}

void tracePhase(const sim::World& world, const sim::Body& object, const std::string& phase,
                const Eigen::Vector3d& start, const std::optional<Pose>& tcp,
                const std::string& label) {
  struct Touch {
    double force = 0;
    Eigen::Vector3d at = Eigen::Vector3d::Zero();  // sum of the contact points (world)
    int points = 0;
  };
  std::map<std::string, Touch> touches;  // per touching link, in the order of their names
  for (const sim::ContactPoint& c : world.contacts(object.name())) {
    Touch& t = touches[c.body_b + "/" + c.link_b];
    t.force += c.normal_force;
    t.at += c.position;
    ++t.points;
  }
  // One inverse for every point put in the tool frame; the same three-figure form for each.
  const std::optional<Pose> tool_from_world =
      tcp ? std::optional<Pose>(tcp->inverse()) : std::nullopt;
  auto triple = [](const Eigen::Vector3d& v) {
    return fmt::format("({:+.3f}, {:+.3f}, {:+.3f})", v.x(), v.y(), v.z());
  };
  std::string touching;
  for (const auto& [link, t] : touches) {
    touching += fmt::format("{}{} {:.1f} N", touching.empty() ? "" : ", ", link, t.force);
    if (tool_from_world)
      touching += " at " + triple(*tool_from_world * Eigen::Vector3d(t.at / t.points));
  }
  const Eigen::Vector3d now = object.linkPose(-1).translation();
  const std::string in_tool =
      tool_from_world ? "; in the tool frame " + triple(*tool_from_world * now) + " m" : "";
  log().info("{}t = {:6.3f} s  after {:<9} object moved {} m{}; touching{}: {}",
             label.empty() ? "" : label + ": ", world.time(), phase, triple(now - start), in_tool,
             tcp ? " (where, in the tool frame)" : "", touching.empty() ? "nothing" : touching);
}

HoldRecord executeAndHold(sim::World& world, const sim::Body& object, GraspSequence sequence,
                          const HoldWatch& watch) {
  HoldRecord record;
  sequence.judge = [&] {
    HoldJudge judge(watch.settings, watch.table_height, sequence.object_body, watch.effector_body);
    record = watchHold(judge, world, object, watch.tcp, watch.commanded_force);
    return Verdict{record.held, record.reason, record.detail};
  };
  const Execution e = executeGrasp(world, object, sequence);
  if (!e.lifted) {
    record.reason = e.verdict.reason;
    record.detail = e.verdict.detail;
  }
  return record;
}

}  // namespace orangesim::trial
