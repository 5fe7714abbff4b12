#include "trial/judge.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/log.h"
#include "trial/grasp_quality.h"

namespace orangesim::trial {

HoldJudge::HoldJudge(const JudgeSettings& settings, double table_height, std::string object,
                     std::string effector)
    : settings_(settings),
      table_height_(table_height),
      object_(std::move(object)),
      effector_(std::move(effector)) {}

double HoldJudge::lowestAboveTable(const sim::Body& object) const {
  return object.lowestZ() - table_height_;
}

void HoldJudge::start(const sim::World& world, const sim::Body& object, const Pose& tcp) {
  start_relative_ = tcp.inverse() * object.linkPose(-1);
  start_time_ = last_contact_ = world.time();
  record_.lift_height = lowestAboveTable(object);
  std::vector<QualityContact> contacts;
  for (const sim::ContactPoint& c : world.contacts(object_, effector_))
    contacts.push_back({c.position, c.normal, c.friction});  // the normal points into the object
  record_.start_contacts = int(contacts.size());
  try {
    const GraspQuality q = graspQuality(contacts, object.centerOfMass(-1));
    record_.epsilon = q.epsilon;
    record_.wrench_volume = q.volume;
  } catch (const Error& e) {
    log().warn("judge: no grasp quality for this hold: {}", e.what());
  }
}

void HoldJudge::observe(const sim::World& world, const sim::Body& object, const Pose& tcp,
                        double commanded_force) {
  if (done_) return;
  const auto contacts = world.contacts(object_, effector_);
  double force = 0;
  for (const auto& c : contacts) force += c.normal_force;
  if (!contacts.empty()) last_contact_ = world.time();
  ++samples_;
  contacts_sum_ += double(contacts.size());
  force_sum_ += force;
  commanded_sum_ += commanded_force;
  const Pose relative = tcp.inverse() * object.linkPose(-1);
  record_.slip =
      std::max(record_.slip, (relative.translation() - start_relative_.translation()).norm());
  if (slip_onset_ < 0 && record_.slip > settings_.slip_tolerance) slip_onset_ = world.time();
  record_.held_for = world.time() - start_time_;
  record_.mean_contacts = contacts_sum_ / double(samples_);
  record_.grip_force = force_sum_ / double(samples_);
  record_.commanded_force = commanded_sum_ / double(samples_);

  const double height = lowestAboveTable(object);
  if (height < settings_.margin) {
    fail(world,
         fmt::format("the object's lowest point fell to {:.3f} m above the table after {:.2f} s",
                     height, record_.held_for));
  } else if (world.time() - last_contact_ > settings_.contact_grace) {
    fail(world, fmt::format("no contact with the {} for {:.2f} s, after {:.2f} s of hold",
                            effector_, world.time() - last_contact_, record_.held_for));
  } else if (record_.held_for >= settings_.hold_time - 1e-9) {
    done_ = true;
    record_.held = true;
    record_.reason = "held";
    record_.detail =
        fmt::format("held {:.1f} s, slip {:.1f} mm", record_.held_for, 1000 * record_.slip);
  }
}

void HoldJudge::fail(const sim::World& world, const std::string& what) {
  done_ = true;
  record_.held = false;
  // Sliding out of the fingers shows as a displacement that grew for a while before the object
  // was lost; a drop loses it at once.
  const bool slid = slip_onset_ >= 0 && world.time() - slip_onset_ > 0.1;
  record_.reason = slid ? "slipped" : "dropped";
  record_.detail =
      what + (slid ? fmt::format(" (sliding since t = {:.2f} s)", slip_onset_ - start_time_) : "");
}

HoldRecord watchHold(HoldJudge& judge, sim::World& world, const sim::Body& object,
                     const std::function<Pose()>& tcp,
                     const std::function<double()>& commanded_force) {
  const double lifted = judge.lowestAboveTable(object);
  if (lifted < judge.settings().margin) {
    // It was touched after closing but stayed down: it slid out of the grasp while lifting.
    HoldRecord r;
    r.reason = "slipped";
    r.detail = fmt::format(
        "the object slid out while lifting ({:.3f} m above the table after the lift)", lifted);
    return r;
  }
  judge.start(world, object, tcp());
  while (!judge.done()) {
    world.step();
    judge.observe(world, object, tcp(), commanded_force());
  }
  HoldRecord record = judge.record();
  const JudgeSettings& s = judge.settings();
  if (record.held && s.disturbance.enabled)
    record.disturbance = disturb(world, world.body(object.name()), tcp, s.disturbance,
                                 s.slip_tolerance, judge.tableHeight() + s.margin);
  return record;
}

HoldRecord simulationErrorRecord(const sim::SimulationError& error) {
  HoldRecord r;
  r.reason = "sim error";
  r.detail = error.what();
  return r;
}

HoldRecord recordHold(sim::World& world, std::chrono::steady_clock::time_point wall_start,
                      const std::function<HoldRecord()>& hold) {
  HoldRecord record;
  try {
    record = hold();
  } catch (const sim::SimulationError& e) {
    record = simulationErrorRecord(e);
  }
  stampRecord(record, world, wall_start);
  return record;
}

void stampRecord(HoldRecord& record, const sim::World& world,
                 std::chrono::steady_clock::time_point wall_start) {
  record.sim_time = world.time();
  record.solver_iterations = world.meanSolverIterations();
  record.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
}

}  // namespace orangesim::trial
