#include "obscal/simulation/motion_type.h"

#include <array>
#include <utility>

#include "obscal/core/errors.h"

namespace obscal {
namespace simulation {
namespace {

struct MotionTypeInfo {
  MotionType type;
  const char* name;
  const char* description;
};

// One table, so names, descriptions and the enum cannot drift apart.
const std::array<MotionTypeInfo, 11> kMotionTypes{{
    {MotionType::kGeneral, "general", "rotation about changing axes, 3-axis translation, varying speed"},
    {MotionType::kOneAxisRotation, "one-axis-rotation", "rotation about one fixed axis with 3-axis translation"},
    {MotionType::kConstantAngularAndLinearVelocity, "constant-angular-linear-velocity",
     "constant body angular and linear velocity (a helix)"},
    {MotionType::kConstantRotation, "constant-rotation", "no rotation, 3-axis translation"},
    {MotionType::kOneAxisTranslationWithoutRotation, "one-axis-translation",
     "no rotation, translation along one line with varying speed"},
    {MotionType::kConstantVelocityWithoutRotation, "constant-velocity", "no rotation, straight line at constant speed"},
    {MotionType::kOneAxisRotationWithoutTranslation, "rotation-only",
     "rotation about one fixed axis with varying rate, no translation"},
    {MotionType::kConstantAngularVelocityWithoutTranslation, "constant-angular-velocity",
     "rotation about one fixed axis at constant rate, no translation"},
    {MotionType::kNoMotion, "static", "no motion"},
    {MotionType::kConstantBodyAcceleration, "constant-acceleration",
     "no rotation, constant acceleration (VINS scale degeneracy)"},
    {MotionType::kPlanar, "planar", "planar ground-robot driving: yaw only, translation in the plane"},
}};

const std::array<std::pair<Constraint, const char*>, 10> kConstraintNames{{
    {Constraint::kConstantRotation, "constant-rotation"},
    {Constraint::kFixedRotationAxis, "fixed-rotation-axis"},
    {Constraint::kConstantAngularVelocity, "constant-angular-velocity"},
    {Constraint::kConstantBodyVelocity, "constant-body-velocity"},
    {Constraint::kConstantWorldVelocity, "constant-world-velocity"},
    {Constraint::kOneAxisTranslation, "one-axis-translation"},
    {Constraint::kPlanarTranslation, "planar-translation"},
    {Constraint::kNoTranslation, "no-translation"},
    {Constraint::kConstantBodyAcceleration, "constant-body-acceleration"},
    {Constraint::kConstantWorldAcceleration, "constant-world-acceleration"},
}};

const MotionTypeInfo& info(MotionType type) {
  for (const MotionTypeInfo& entry : kMotionTypes) {
    if (entry.type == type) return entry;
  }
  throw InvalidArgument("unknown MotionType value " + std::to_string(static_cast<int>(type)));
}

}  // namespace

const std::vector<MotionType>& allMotionTypes() {
  static const std::vector<MotionType> types = [] {
    std::vector<MotionType> all;
    for (const MotionTypeInfo& entry : kMotionTypes) all.push_back(entry.type);
    return all;
  }();
  return types;
}

const std::vector<Constraint>& allConstraints() {
  static const std::vector<Constraint> constraints = [] {
    std::vector<Constraint> all;
    for (const auto& entry : kConstraintNames) all.push_back(entry.first);
    return all;
  }();
  return constraints;
}

std::string motionTypeName(MotionType type) { return info(type).name; }

std::string motionTypeDescription(MotionType type) { return info(type).description; }

MotionType parseMotionType(const std::string& name) {
  std::string valid;
  for (const MotionTypeInfo& entry : kMotionTypes) {
    if (name == entry.name) return entry.type;
    valid += (valid.empty() ? "" : ", ") + std::string(entry.name);
  }
  throw InvalidArgument("unknown motion type '" + name + "'; valid: " + valid);
}

std::string constraintName(Constraint constraint) {
  for (const auto& entry : kConstraintNames) {
    if (entry.first == constraint) return entry.second;
  }
  throw InvalidArgument("unknown Constraint value " + std::to_string(static_cast<int>(constraint)));
}

}  // namespace simulation
}  // namespace obscal
