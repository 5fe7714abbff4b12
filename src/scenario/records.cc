#include "scenario/records.h"

namespace orangesim::scenario {

nlohmann::json toJson(const trial::HoldRecord& r) {
  nlohmann::json j = {{"held", r.held},
                      {"reason", r.reason},
                      {"detail", r.detail},
                      {"held_for_s", r.held_for},
                      {"slip_m", r.slip},
                      {"mean_contacts", r.mean_contacts},
                      {"grip_force_n", r.grip_force},
                      {"commanded_force_n", r.commanded_force},
                      {"lift_height_m", r.lift_height},
                      {"sim_time_s", r.sim_time},
                      {"wall_time_s", r.wall_time},
                      {"solver_iterations", r.solver_iterations},
                      {"epsilon", r.epsilon},
                      {"wrench_hull_volume", r.wrench_volume},
                      {"start_contacts", r.start_contacts}};
  if (r.disturbance.ran)
    j["disturbance"] = {{"shakes_survived", r.disturbance.shakes_survived},
                        {"shake_failed", r.disturbance.shake_failed},
                        {"pull_resisted_n", r.disturbance.pull_resisted},
                        {"pull_held_max", r.disturbance.pull_held_max}};
  return j;
}

nlohmann::json toJson(const trial::RobotTrialRecord& r) {
  using nlohmann::json;
  json candidates = json::array();
  for (const trial::BinCandidate& c : r.candidates) {
    json arms = json::object();
    for (const auto& [arm, f] : c.arms)
      arms[scene::armName(arm)] = {
          {"feasible", f.feasible}, {"why_not", f.why_not}, {"plan_s", f.plan_seconds}};
    json jc = {{"bin", c.bin},
               {"pixel", {c.rect.center.row, c.rect.center.col}},
               {"angle_rad", c.rect.angle},
               {"width_px", c.rect.opening},
               {"score", c.score},
               {"placed", c.placed},
               {"sees", c.sees},
               {"arms", arms}};
    if (c.placed) {
      const Eigen::Vector3d t = c.tcp.translation(), a = c.tcp.rotation().col(0),
                            cl = c.tcp.rotation().col(1);
      jc["grasp_m"] = {t.x(), t.y(), t.z()};
      jc["approach"] = {a.x(), a.y(), a.z()};
      jc["closing"] = {cl.x(), cl.y(), cl.z()};
      jc["opening_m"] = c.opening;
    }
    candidates.push_back(jc);
  }
  const Eigen::Vector3d p = r.object_position;
  json j = {{"scenario", r.scenario},
            {"object", r.object},
            {"arm", scene::armName(r.arm)},
            {"effector", scene::toString(r.arm)},
            {"trial", r.trial},
            {"seed", r.seed},
            {"object_position_m", {p.x(), p.y(), p.z()}},
            {"object_yaw_rad", r.object_yaw},
            {"candidates", candidates},
            {"executed_bin", r.executed_bin},
            {"executed_candidate", r.executed_candidate},
            {"success", r.success},
            {"reason", r.reason},
            {"detail", r.detail},
            {"grip_force_n", r.hold.grip_force},
            {"times_s",
             {{"settle", r.settle_seconds},
              {"render", r.render_seconds},
              {"propose", r.propose_seconds},
              {"plan", r.plan_seconds},
              {"execute", r.execute_seconds},
              {"wall", r.wall_seconds},
              {"sim", r.sim_seconds}}}};
  if (!r.hold.reason.empty()) j["hold"] = toJson(r.hold);
  return j;
}

TrialResult trialResultFromJson(const nlohmann::json& j) {
  TrialResult t;
  t.object = j.at("object").get<std::string>();
  t.arm = scene::parseArm(j.at("arm").get<std::string>());
  t.trial = j.at("trial").get<int>();
  t.seed = j.at("seed").get<std::uint64_t>();
  t.success = j.at("success").get<bool>();
  t.reason = j.at("reason").get<std::string>();
  const int executed = j.value("executed_candidate", -1);
  if (executed >= 0 && std::size_t(executed) < j.at("candidates").size())
    t.executed_sees = j.at("candidates").at(std::size_t(executed)).value("sees", "");
  const nlohmann::json& s = j.at("times_s");
  t.settle_seconds = s.at("settle");
  t.render_seconds = s.at("render");
  t.propose_seconds = s.at("propose");
  t.plan_seconds = s.at("plan");
  t.execute_seconds = s.at("execute");
  t.wall_seconds = s.at("wall");
  t.sim_seconds = s.at("sim");
  return t;
}

}  // namespace orangesim::scenario
