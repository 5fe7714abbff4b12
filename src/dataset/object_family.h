// dataset: procedural objects for dataset generation. Each family draws random dimensions
// (graspable by the gripper's 9 cm stroke somewhere, at most about 30 cm long), a density and a
// friction coefficient, and builds the object from convex parts (solids.h): boxes, cylinders,
// spheres, ellipsoids, solids of revolution (pear, bottle and vase profiles), mugs with handles,
// bowls, L- and T-shaped bars and tori. writeObject() turns one into an OBJ (one group per
// convex part, drawn and collided alike) and a URDF with its mass, inertia and friction.
#pragma once

#include <string>
#include <vector>

#include "core/rng.h"
#include "sim/mesh.h"

namespace orangesim::dataset {

enum class ObjectFamily {
  kBox,
  kCylinder,
  kSphere,
  kEllipsoid,
  kPear,
  kBottle,
  kVase,
  kMug,
  kBowl,
  kLBar,
  kTBar,
  kTorus
};

std::string toString(ObjectFamily family);                // "box", "cylinder", ...
ObjectFamily parseObjectFamily(const std::string& name);  // throws Error naming the families
const std::vector<ObjectFamily>& allObjectFamilies();
// "all" or a comma-separated list of family names.
std::vector<ObjectFamily> parseObjectFamilies(const std::string& list);

struct ObjectRanges {
  double max_stroke = 0.09;   // m: some cross-section of the object fits within this, with margin
  double max_length = 0.30;   // m: the longest extent
  double density_min = 150;   // kg/m^3 (foam) ...
  double density_max = 900;   // ... (wood, full bottles)
  double max_mass = 1.2;      // kg: heavier draws are lightened to this (hollow, say)
  double friction_min = 0.4;  // lateral, against the pads' 1.0 (Bullet multiplies the two)
  double friction_max = 1.0;
};

struct ProceduralObject {
  std::string name;  // unique within a dataset: "<family>_<index>"
  ObjectFamily family = ObjectFamily::kBox;
  // Convex parts in the object's frame: origin at the centre of the bounding box's bottom face,
  // z up, as the object stands when made.
  std::vector<sim::TriangleMesh> parts;
  double density = 0;  // kg/m^3 as drawn
  double mass = 0;     // kg
  double friction = 0.5;
  Eigen::Vector3d color{0.5, 0.5, 0.5};
};

// The name makeObject gives object `index` of `family`: "<index, 5 digits>_<family>". The number
// comes first so that sorted names interleave the families, as Jacquard's hashed names do: the
// usual split (sorted objects, the last part for testing) then holds out instances of every
// family, not the last families whole.
std::string objectName(ObjectFamily family, int index);

// Object `index` of `family`, drawn from `rng`.
ProceduralObject makeObject(ObjectFamily family, int index, Rng& rng,
                            const ObjectRanges& ranges = {});

// Writes DIR/<name>.obj and DIR/<name>.urdf (one link; mass properties from the parts at
// uniform density; rolling and spinning friction 0.001 as OBJECTS.md's). Returns the URDF path.
std::string writeObject(const ProceduralObject& object, const std::string& dir);

}  // namespace orangesim::dataset
