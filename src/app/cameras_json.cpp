#include "app/cameras_json.h"

#include "app/sample_output.h"

#include <cmath>
#include <numbers>

namespace flythrough {

std::string frame_file_name(int frame, int frame_count) {
  const int digits = std::max(5, static_cast<int>(std::to_string(std::max(0, frame_count - 1)).size()));
  std::string number = std::to_string(frame);
  if (static_cast<int>(number.size()) < digits) number.insert(0, size_t(digits) - number.size(), '0');
  return "frame_" + number + ".png";
}

namespace {

void append_intrinsics(std::string& out, double fov_deg, int width, int height, const char* indent) {
  const double fl_y = 0.5 * height / std::tan(0.5 * fov_deg * std::numbers::pi / 180);
  const double fl_x = fl_y;  // square pixels
  const double angle_x = 2 * std::atan(0.5 * width / fl_x);
  auto field = [&](const char* key, double v, bool comma = true) {
    out += indent;
    out += '"';
    out += key;
    out += "\": ";
    append_number(out, v);
    if (comma) out += ',';
    out += '\n';
  };
  field("camera_angle_x", angle_x);
  field("fl_x", fl_x);
  field("fl_y", fl_y);
  field("cx", width / 2.0);
  field("cy", height / 2.0);
  field("w", width);
  field("h", height);
}

}  // namespace

std::string cameras_json(const CameraPath& path, double fps, int width, int height) {
  const bool animated_fov = !path.spec().fov_keys.empty();
  const std::vector<double> times = frame_times(path.duration(), fps, path.closed());
  const int count = static_cast<int>(times.size());
  std::string out = "{\n";
  if (!animated_fov) append_intrinsics(out, path.spec().fov, width, height, "  ");
  out += "  \"frames\": [\n";
  for (int k = 0; k < count; ++k) {
    const CameraSample c = path.at(times[size_t(k)]);
    const dvec3 right = c.frame.right(), up = c.frame.up, back = -c.frame.forward;
    out += "    {\n      \"file_path\": \"" + frame_file_name(k, count) + "\",\n";
    if (animated_fov) append_intrinsics(out, c.fov_deg, width, height, "      ");
    out += "      \"time\": ";
    append_number(out, c.t);
    out += ",\n      \"transform_matrix\": [\n";
    const double m[4][4] = {{right.x, up.x, back.x, c.position.x},
                            {right.y, up.y, back.y, c.position.y},
                            {right.z, up.z, back.z, c.position.z},
                            {0, 0, 0, 1}};
    for (int r = 0; r < 4; ++r) {
      out += "        [";
      for (int col = 0; col < 4; ++col) {
        if (col) out += ", ";
        append_number(out, m[r][col]);
      }
      out += r < 3 ? "],\n" : "]\n";
    }
    out += k + 1 < count ? "      ]\n    },\n" : "      ]\n    }\n";
  }
  out += "  ]\n}\n";
  return out;
}

}  // namespace flythrough
