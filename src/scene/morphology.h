// scene: the end effectors' morphology as a scenario changes it (the gripper's pads and stroke;
// the hand's phalanx lengths, fingers and palm) and objects made bigger or smaller, applied to
// the shipped URDFs at run time. A variant is written as a URDF file of its own (its name carries
// a digest of its text, so equal variants share one file) and read back through loadUrdf, which
// checks it like every shipped URDF.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "scene/effector.h"
#include "sim/urdf_edit.h"

namespace orangesim::scene {

struct GripperMorphology {
  std::optional<double> pad_width;   // m along the jaw (the URDF's 0.05)
  std::optional<double> pad_length;  // m along the approach, about the pads' centre (0.11)
  std::optional<double> stroke;      // m per finger: the finger joints' upper limit (0.045)
};

struct HandMorphology {
  // Length scale of every phalanx of a finger (thumb, index, middle, ring, little), 1 = the
  // shipped hand's. The next phalanx moves with the end of the one it hangs from.
  std::map<std::string, double> phalanx_scale;
  // The fingers the hand has: 5, or 4, 3, 2 (the little, then the ring, then the middle finger
  // removed; the thumb and the index stay). The middle/ring/little motor's tension is shared by
  // the tendons left.
  int fingers = 5;
  std::optional<double> palm_width;  // m across the fingers (the URDF's 0.085); the fingers
                                     // and the thumb spread with it
};

struct Morphology {
  GripperMorphology gripper;
  HandMorphology hand;
  bool isDefault() const;
  // The values set, as scenario keys: "gripper.pad_width=0.06 hand.phalanx_scale.index=1.2".
  std::string describe() const;
};

// The fingers of the hand by name, thumb first: what phalanx_scale may name.
const std::vector<std::string>& handFingers();

// Throws Error naming the value that is out of its range: pad_width 0.005-0.2 m, pad_length
// 0.01-0.3 m, stroke 0.005-0.1 m, phalanx_scale 0.3-3 (of the five fingers by name), fingers
// 2-5, palm_width 0.05-0.2 m.
void checkMorphology(const Morphology& m);

// Applies `m` to the links of `urdf` that it finds: the gripper's to a URDF holding the gripper,
// the hand's to one holding the hand (the robot's holds both). Throws Error when a value is out
// of its range (what the message names) or a link it changes is not as the shipped model's.
void applyMorphology(const Morphology& m, sim::UrdfEditor& urdf);

// The URDF at `urdf_path` with morphology `m` applied, written under `dir` as
// STEM.DIGEST.urdf and checked (loadUrdf); returns its path. A default morphology returns
// `urdf_path` itself and writes nothing.
std::string morphologyVariant(const std::string& urdf_path, const Morphology& m,
                              const std::string& dir);

// The object at `urdf_path` (a YCB mesh folder's too) scaled uniformly by `scale` about its
// frame on the table, of the same density (mass by scale^3), written and checked as above; a
// scale of 1 returns `urdf_path`.
std::string scaledObjectVariant(const std::string& urdf_path, double scale, const std::string& dir);

}  // namespace orangesim::scene
