// scenario (internal): field readers shared by the scenario files' readers: checked numbers,
// the scenario's name, the robot scenes' table and object.
#pragma once

#include <string>

#include "core/config.h"

namespace orangesim::scenario::internal {

double nonNegative(const Config& c, const std::string& key, double fallback);
double fraction(const Config& c, const std::string& key, double fallback);  // in [0, 1]
// A number within [lo, hi]; the error names the key, the value and the range with its `unit`.
// What keeps a scenario from running without end (a lift at 1 nm/s) or silently wrong.
double inRange(const Config& c, const std::string& key, double fallback, double lo, double hi,
               const std::string& unit);
// Throws when a phase would take more than kMaxPhaseTime of simulated time (a lift of 1 m at
// 1 mm/s): `what` names the phase and the keys it comes from.
constexpr double kMaxPhaseTime = 120.0;  // s
void checkPhaseTime(const Config& c, const std::string& key, double seconds,
                    const std::string& what);
// A whole number within [lo, hi] (a count: steps, iterations, cycles, pixels).
int wholeInRange(const Config& c, const std::string& key, int fallback, int lo, int hi,
                 const std::string& unit);
// Whether `path` names a file, never throwing: a name the file system refuses (too long, say)
// is no file either.
bool fileExists(const std::string& path);
// The scenario's `name`, by default its file name without the extension.
std::string scenarioName(const Config& c);
// The scenario's `table`, where only its height may be set (the robot's scenes).
double robotTableHeight(const Config& c, double fallback);
// The scenario's `object`, an id under project_root/objects/ whose URDF must exist.
std::string objectId(const Config& c, const std::string& project_root);

}  // namespace orangesim::scenario::internal
