#include "live/light_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace raystep::inspect {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
// Light intensities live in [0, 1] per channel (docs/scene-format.md); a step is a tenth.
constexpr double kIntensityStep = 0.1;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", std::abs(v) < 5e-13 ? 0.0 : v);
  return text;
}

std::string vec(const Vec3& v) {
  return "(" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ")";
}

// The direction turned about world OY by `angle` (radians), or tilted up by it: the two ways a
// person aims a spot without typing its components.
Vec3 turned(const Vec3& d, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return glm::normalize(Vec3(c * d.x + s * d.z, d.y, -s * d.x + c * d.z));
}

Vec3 tilted(const Vec3& d, double angle) {
  const double horizontal = std::hypot(d.x, d.z);
  const double elevation = std::clamp(std::atan2(d.y, horizontal) + angle, -1.5607, 1.5607);
  const double azimuth = horizontal > 1e-12 ? std::atan2(d.z, d.x) : 0.0;
  return Vec3(std::cos(elevation) * std::cos(azimuth), std::sin(elevation),
              std::cos(elevation) * std::sin(azimuth));
}

}  // namespace

const char* light_field_name(LightField f) {
  static const char* names[kLightFieldCount] = {"type",
                                                "position x",
                                                "position y",
                                                "position z",
                                                "direction (turn about OY)",
                                                "direction (tilt)",
                                                "cone",
                                                "intensity"};
  return names[static_cast<int>(f)];
}

void LightPanel::fit(const SceneDescription& d) {
  const int n = static_cast<int>(d.lights.size());
  if (n == 0)
    chosen_ = -1;
  else
    chosen_ = std::clamp(chosen_, 0, n - 1);
}

void LightPanel::choose(int light, const SceneDescription& d) {
  chosen_ = light;
  fit(d);
}

void LightPanel::next_light(int by, const SceneDescription& d) {
  const int n = static_cast<int>(d.lights.size());
  if (n == 0) {
    chosen_ = -1;
    return;
  }
  chosen_ = ((chosen_ < 0 ? 0 : chosen_ + by) % n + n) % n;
}

void LightPanel::next_field(int by) {
  field_ = static_cast<LightField>(
      ((static_cast<int>(field_) + by) % kLightFieldCount + kLightFieldCount) % kLightFieldCount);
}

bool LightPanel::step(SceneDescription& d, int sign, double distance, double degrees) const {
  if (chosen_ < 0 || chosen_ >= static_cast<int>(d.lights.size())) return false;
  Light& l = d.lights[chosen_].light;
  switch (field_) {
    case LightField::type: {
      const int n = static_cast<int>(kLightTypeNames.size());
      l.type = static_cast<LightType>(((static_cast<int>(l.type) + sign) % n + n) % n);
      break;
    }
    case LightField::x:
      l.position.x += sign * distance;
      break;
    case LightField::y:
      l.position.y += sign * distance;
      break;
    case LightField::z:
      l.position.z += sign * distance;
      break;
    case LightField::turn:
      l.direction = turned(l.direction, sign * degrees * kDegree);
      break;
    case LightField::tilt:
      l.direction = tilted(l.direction, sign * degrees * kDegree);
      break;
    case LightField::cone:
      // The scene file's bounds: a half-angle in (0, 90] degrees.
      l.cone = std::clamp(l.cone + sign * degrees * kDegree, 0.1 * kDegree, 90.0 * kDegree);
      break;
    case LightField::intensity:
      for (int k = 0; k < 3; ++k) {
        // Rounded to the step, so that ten steps down from 1 are exactly 0 and back again 1.
        const double v = std::round((l.intensity[k] + sign * kIntensityStep) * 1e6) / 1e6;
        l.intensity[k] = std::clamp(v, 0.0, 1.0);
      }
      break;
  }
  return true;
}

std::string LightPanel::text(const SceneDescription& d) const {
  if (chosen_ < 0 || chosen_ >= static_cast<int>(d.lights.size()))
    return "lights: none (Insert adds one at the origin)";
  const LightDescription& ld = d.lights[chosen_];
  const Light& l = ld.light;
  std::string s = "light " + std::to_string(chosen_ + 1) + " of " +
                  std::to_string(d.lights.size()) +
                  (ld.name.empty() ? "" : " \"" + ld.name + "\"") + "\n";
  auto line = [&](LightField f, const std::string& value) {
    s += std::string(f == field_ ? "> " : "  ") + light_field_name(f) + ": " + value + "\n";
  };
  line(LightField::type, light_type_name(l.type));
  line(LightField::x, number(l.position.x));
  line(LightField::y, number(l.position.y));
  line(LightField::z, number(l.position.z));
  line(LightField::turn, vec(l.direction));
  line(LightField::tilt, vec(l.direction));
  line(LightField::cone, number(l.cone / kDegree) + " degrees" +
                             (l.type == LightType::omni ? " (omni: not used)" : ""));
  line(LightField::intensity, "(" + number(l.intensity.r) + ", " + number(l.intensity.g) + ", " +
                                  number(l.intensity.b) + ")");
  s.pop_back();
  return s;
}

}  // namespace raystep::inspect
