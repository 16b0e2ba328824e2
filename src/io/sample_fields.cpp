// The names of the sample fields (the JSON samples' keys), for choosing which are written.
#include <array>
#include <string>

#include "flightpath/io/writers.hpp"
#include "io/document_detail.hpp"
#include "io/sample_fields.hpp"
#include "io/strict_json.hpp"

namespace flightpath {
namespace {

struct FieldName {
  SampleField field;
  const char* name;
  const char* columns;  // Its CSV columns.
};

// In the order the writers write them.
constexpr std::array<FieldName, 14> kFieldNames{{
    {kFieldU, "u", "u"},
    {kFieldS, "s", "s"},
    {kFieldTime, "time", "time"},
    {kFieldSpeed, "speed", "speed"},
    {kFieldAcceleration, "acceleration", "acceleration"},
    {kFieldLateralAccel, "lateral_accel", "lateral_accel"},
    {kFieldJerk, "jerk", "jerk"},
    {kFieldPosition, "position", "x,y,z"},
    {kFieldTangent, "tangent", "tx,ty,tz"},
    {kFieldCurvature, "curvature", "curvature"},
    {kFieldOrientation, "orientation", "qx,qy,qz,qw"},
    {kFieldAim, "aim", "aim_x,aim_y,aim_z"},
    {kFieldFov, "fov", "fov"},
    {kFieldFocusDistance, "focus_distance", "focus_distance"},
}};

}  // namespace

Result<unsigned> parse_sample_fields(std::string_view list) {
  unsigned fields = 0;
  size_t at = 0;
  for (;;) {
    const size_t comma = list.find(',', at);
    const std::string_view name =
        list.substr(at, comma == std::string_view::npos ? std::string_view::npos : comma - at);
    if (name.empty())
      return Error{ErrorCode::kInvalidInput, "",
                   "expected field names separated by commas, such as u,position"};
    unsigned field = 0;
    std::string_view best;
    size_t best_distance = 3;  // Suggest names at most two edits away.
    for (const FieldName& f : kFieldNames) {
      if (name == f.name) field = f.field;
      const size_t d = io_detail::edit_distance(name, f.name, best_distance);
      if (d < best_distance) best_distance = d, best = f.name;
    }
    if (!field) {
      std::string message = "unknown sample field " + io_detail::quote(name);
      if (!best.empty()) message += " (did you mean \"" + std::string(best) + "\"?)";
      return Error{ErrorCode::kInvalidInput, "",
                   message + "; fields: " + sample_field_names(kAllSampleFields)};
    }
    if (fields & field)
      return Error{ErrorCode::kInvalidInput, "",
                   "sample field " + io_detail::quote(name) + " is repeated"};
    fields |= field;
    if (comma == std::string_view::npos) return fields;
    at = comma + 1;
  }
}

std::string sample_field_names(unsigned fields) {
  std::string out;
  for (const FieldName& f : kFieldNames)
    if (fields & f.field) {
      if (!out.empty()) out += ',';
      out += f.name;
    }
  return out;
}

namespace io_detail {

std::string csv_columns(unsigned fields) {
  std::string header;
  for (const FieldName& f : kFieldNames)
    if (fields & f.field) {
      if (!header.empty()) header += ',';
      header += f.columns;
    }
  return header + '\n';
}

unsigned fields_of(const Samples& samples) {
  unsigned fields = kFieldU | kFieldS | kFieldPosition | kFieldTangent | kFieldCurvature;
  if (!samples.time.empty()) fields |= kFieldTime | kFieldSpeed | kFieldAcceleration;
  if (!samples.lateral_accel.empty()) fields |= kFieldLateralAccel;
  if (!samples.jerk.empty()) fields |= kFieldJerk;
  if (!samples.orientation.empty()) fields |= kFieldOrientation;
  if (!samples.aim.empty()) fields |= kFieldAim;
  if (!samples.fov.empty()) fields |= kFieldFov;
  if (!samples.focus_distance.empty()) fields |= kFieldFocusDistance;
  return fields;
}

}  // namespace io_detail

unsigned sample_fields_of(const PlanSampler& sampler) {
  unsigned fields = kFieldU | kFieldS | kFieldPosition | kFieldTangent | kFieldCurvature;
  if (sampler.timed())
    fields |= kFieldTime | kFieldSpeed | kFieldAcceleration | kFieldLateralAccel | kFieldJerk;
  if (sampler.framed()) fields |= kFieldOrientation;
  if (sampler.aimed()) fields |= kFieldAim;
  if (sampler.has_fov()) fields |= kFieldFov;
  if (sampler.has_focus()) fields |= kFieldFocusDistance;
  return fields;
}

}  // namespace flightpath
