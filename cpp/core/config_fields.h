// The field tables of the configuration's sections (config_fields.cpp), read by the one
// mechanism in config.cpp that parses, checks and writes every section. Internal to
// cpp/core: everything else goes through config.h.
#pragma once

#include <vector>

#include "core/config.h"

namespace vgrasp::config_detail {

/// One key: where its value lives in the section struct and how it is described.
struct Field {
  FieldInfo::Kind kind;
  const char* name;
  void* ptr;
  double lo = 0, hi = 0;
  const char* choices = "";
  const char* unit = "";
  const char* doc = "";
  const char* source = "";
  bool lo_open = false, odd = false, zero_off = false, preset = false;

  /// Where a realism profile's values of this key come from.
  Field from(const char* s) const {
    Field f = *this;
    f.source = s;
    return f;
  }
  /// The same field with one flag set: `above()` the lower bound itself is not allowed,
  /// `odd_only()` odd integers only, `or_off()` 0 is allowed besides [lo, hi] ("off").
  Field with(bool Field::*flag) const {
    Field f = *this;
    f.*flag = true;
    return f;
  }
  Field above() const { return with(&Field::lo_open); }
  Field odd_only() const { return with(&Field::odd); }
  Field or_off() const { return with(&Field::zero_off); }
};

std::vector<Field> fields_of(VisionConfig& s);
std::vector<Field> fields_of(HandConfig& s);  ///< its scalar keys; the fingers are FingerConfig sections
std::vector<Field> fields_of(FingerConfig& s);
std::vector<Field> fields_of(QualityConfig& s);
std::vector<Field> fields_of(GAConfig& s);
std::vector<Field> fields_of(ExhaustiveConfig& s);
std::vector<Field> fields_of(TrajectoryConfig& s);
std::vector<Field> fields_of(SimulationConfig& s);
std::vector<Field> fields_of(CameraConfig& s);
std::vector<Field> fields_of(ExecutionConfig& s);
std::vector<Field> fields_of(SceneConfig& s);
std::vector<Field> fields_of(DriverConfig& s);
std::vector<Field> fields_of(RealismConfig& s);

/// The same, read-only: the fields are only read through the pointers then.
template <class Section>
std::vector<Field> const_fields(const Section& s) {
  return fields_of(const_cast<Section&>(s));
}

}  // namespace vgrasp::config_detail
