#pragma once
// The light panel of the live window (docs/live.md#the-light-panel): one light of the scene
// chosen, one of its fields chosen, and keys that step that field, as the original program
// edited its lights. No VTK: the window shows text() and draws the chosen light over the image.
#include <string>

#include "scene/description.hpp"

namespace raystep::inspect {

// What a key changes on the chosen light, in the order the field keys step through.
enum class LightField { type, x, y, z, turn, tilt, cone, intensity };
constexpr int kLightFieldCount = 8;

class LightPanel {
 public:
  // The light chosen, or -1 when the scene has none.
  int chosen() const { return chosen_; }
  LightField field() const { return field_; }
  // Keeps the choice inside the scene's lights after lights were added, deleted or the scene
  // replaced.
  void fit(const SceneDescription& d);
  void choose(int light, const SceneDescription& d);
  void next_light(int by, const SceneDescription& d);
  void next_field(int by);
  // Steps the chosen field by `sign` (+1 or -1) steps: positions by `distance`, the direction
  // and the cone by `degrees`, the intensity by 0.1 of full light (every channel, within
  // [0, 1]), the type to the next one. Returns false when there is no light to change.
  bool step(SceneDescription& d, int sign, double distance, double degrees) const;
  // The chosen light's numbers, one field a line, the chosen field marked.
  std::string text(const SceneDescription& d) const;

 private:
  int chosen_ = -1;
  LightField field_ = LightField::intensity;
};

// The field's name as the panel and docs/live.md write it.
const char* light_field_name(LightField f);

}  // namespace raystep::inspect
