#include "scenario/detail_fields.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "scene/robot_scene.h"

namespace orangesim::scenario::internal {

namespace fs = std::filesystem;

double nonNegative(const Config& c, const std::string& key, double fallback) {
  const double v = c.number(key, fallback);
  if (!(v >= 0)) throw Error(c.where(key) + ": must be >= 0");
  return v;
}

double inRange(const Config& c, const std::string& key, double fallback, double lo, double hi,
               const std::string& unit) {
  const double v = c.number(key, fallback);
  if (!(v >= lo && v <= hi))
    throw Error(fmt::format("{}: {} is outside [{}, {}] {}", c.where(key), v, lo, hi, unit));
  return v;
}

int wholeInRange(const Config& c, const std::string& key, int fallback, int lo, int hi,
                 const std::string& unit) {
  const double v = inRange(c, key, fallback, lo, hi, unit);
  if (v != std::floor(v)) throw Error(fmt::format("{}: {} is not a whole number", c.where(key), v));
  return int(v);
}

void checkPhaseTime(const Config& c, const std::string& key, double seconds,
                    const std::string& what) {
  if (!(seconds <= kMaxPhaseTime))
    throw Error(fmt::format("{}: {} would take {:.4g} s of simulated time, more than {} s",
                            c.where(key), what, seconds, kMaxPhaseTime));
}

double fraction(const Config& c, const std::string& key, double fallback) {
  const double v = c.number(key, fallback);
  if (!(v >= 0 && v <= 1)) throw Error(c.where(key) + ": must be in [0, 1]");
  return v;
}

bool fileExists(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

std::string scenarioName(const Config& c) {
  return c.text("name", fs::path(c.origin()).stem().string());
}

double robotTableHeight(const Config& c, double fallback) {
  const Config table = c.section("table");
  table.allowOnly({"height"});
  return inRange(table, "height", fallback, 0.2, 1.5, "m (the robot's table top)");
}

std::string objectId(const Config& c, const std::string& project_root) {
  const std::string id = c.text("object");
  const std::string urdf = scene::objectUrdfPath(project_root, id);
  if (!fileExists(urdf)) throw Error(c.where("object") + ": no URDF at " + urdf);
  return id;
}

}  // namespace orangesim::scenario::internal
