#include "pathfile/detail/arc_length_json.h"

#include "motion/arc_length_spec.h"

#include <variant>
#include <vector>

namespace flythrough::pathfile {

ArcLengthSettings read_arc_length(const Json& value, const std::string& pointer) {
  if (!value.is_object()) {
    fail(pointer, std::string("expected an object such as {\"method\": \"chord-table\", \"samples\": 200}, got ") +
                      value.type_name());
  }
  std::vector<ArcLengthField> fields;
  for (const auto& [key, member] : value.items()) {
    if (member.is_number()) {
      fields.push_back({key, member.get<double>()});
    } else if (member.is_string()) {
      fields.push_back({key, member.get<std::string>()});
    } else {
      fail(child(pointer, key), std::string("expected a number or a name, got ") + member.type_name());
    }
  }
  Result<ArcLengthSettings> settings = arc_length_from_fields(fields);
  if (!settings) {
    const Error& error = settings.error();
    fail(error.where.empty() ? pointer : child(pointer, error.where), error.what);
  }
  return *settings;
}

std::optional<Json> arc_length_json(const ArcLengthSettings& settings) {
  if (is_default(settings)) return std::nullopt;
  Json object = Json::object();
  for (const ArcLengthField& field : arc_length_fields(settings)) {
    const std::string key(field.key);
    if (const double* x = std::get_if<double>(&field.value)) {
      // Counts as integers ("samples": 200), tolerances as the shortest double.
      if (key == "samples" || key == "order" || key == "pieces") {
        object[key] = static_cast<long long>(*x);
      } else {
        object[key] = *x;
      }
    } else {
      object[key] = std::get<std::string>(field.value);
    }
  }
  return object;
}

}  // namespace flythrough::pathfile
