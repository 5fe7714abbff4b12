// trial: the models that a scenario's morphology and object scale make (scene/morphology.h),
// written under a results folder's variants/ before its trials run, and given to the trials.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scene/robot_model.h"
#include "trial/hold.h"
#include "trial/robot_trial.h"

namespace orangesim::trial {

// Sets the hold's effector_variant and object_variant to their URDFs under `dir` when its
// morphology or object scale change them (nothing otherwise). Throws Error for a value out of
// range or a variant that does not load.
void useVariants(HoldScenario& scenario, const std::string& project_root, const std::string& dir);

// Fills scenario.object_variants with each of `objects` scaled, under `dir`, when its
// object_scale is not 1.
void useObjectVariants(RobotTrialScenario& scenario, const std::vector<std::string>& objects,
                       const std::string& project_root, const std::string& dir);

// The robot of `morphology`: the shipped model, or its variant written under `dir`.
std::shared_ptr<const scene::RobotModel> robotVariant(const scene::Morphology& morphology,
                                                      const std::string& project_root,
                                                      const std::string& dir);

}  // namespace orangesim::trial
