#include "live/live_main.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "core/did_you_mean.hpp"
#include "core/error.hpp"
#include "core/output_target.hpp"
#include "core/whole_number.hpp"
#include "display.hpp"
#include "live/live_window.hpp"
#include "scene/run_files.hpp"
#include "scene/scene_json.hpp"

namespace raystep::inspect {

namespace {

std::pair<double, double> point_of(const std::string& text) {
  double a = 0, b = 0;
  char sep = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%lf %c %lf %c", &a, &sep, &b, &extra) != 3 || sep != ',' ||
      !std::isfinite(a) || !std::isfinite(b)) {
    throw InputError("command line", "--click-at", "X,Y (window pixels from the top-left corner)",
                     "\"" + text + "\"");
  }
  return {a, b};
}

// --press and --burst: keys of the table, so that a typo is an error, not a key that does nothing.
void check_key(const std::string& option, const std::string& key) {
  static const std::vector<std::string> names = live_key_names();
  if (std::find(names.begin(), names.end(), key) != names.end()) return;
  const auto meant = did_you_mean(key, names);
  throw InputError("command line", option,
                   "an X key name of the live window's keys (docs/live.md#keys)",
                   "\"" + key + "\"" + (meant ? "; did you mean " + *meant + "?" : ""));
}

// --burst's "KEY,KEY,...".
std::vector<std::string> split_keys(const std::string& text) {
  std::vector<std::string> keys;
  for (size_t at = 0; at <= text.size();) {
    const size_t comma = std::min(text.find(',', at), text.size());
    keys.push_back(text.substr(at, comma - at));
    at = comma + 1;
  }
  return keys;
}

// --drag X,Y,DY: where the drag starts and how far it goes down (negative: up), window pixels.
std::array<double, 3> drag_of(const std::string& text) {
  double v[3] = {0, 0, 0};
  char extra = 0;
  if (std::sscanf(text.c_str(), "%lf , %lf , %lf %c", &v[0], &v[1], &v[2], &extra) != 3 ||
      !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) {
    throw InputError(
        "command line", "--drag",
        "X,Y,DY (where a left drag starts, and how far down it goes, in window pixels)",
        "\"" + text + "\"");
  }
  return {v[0], v[1], v[2]};
}

}  // namespace

int run_live(const LiveArgs& a) {
  // Every option's text first, then the scene, then the outputs: bad input before a display.
  LiveWindowOptions o;
  if (!a.size.empty()) {
    const auto x = a.size.find('x');
    const auto w = parse_whole_number(std::string_view(a.size).substr(0, x));
    const auto h = x == std::string::npos
                       ? std::nullopt
                       : parse_whole_number(std::string_view(a.size).substr(x + 1));
    if (!w || !h || *w < 200 || *h < 150 || *w > 8192 || *h > 8192)
      throw InputError("command line", "--size", "a size from 200x150 to 8192x8192", a.size);
    o.width = static_cast<int>(*w);
    o.height = static_cast<int>(*h);
  }
  RenderOptions options;
  if (!a.stage.empty()) options.stage = *parse_stage(a.stage);  // one_of has checked it
  for (const LiveStep& s : a.steps) {
    if (s.kind == LiveStep::press) check_key("--press", s.value);
    if (s.kind == LiveStep::burst) {
      for (const auto& k : split_keys(s.value)) check_key("--burst", k);
    }
    if (s.kind == LiveStep::click) point_of(s.value);
    if (s.kind == LiveStep::drag) drag_of(s.value);
  }
  SceneDescription description = load_scene_description(a.scene);
  std::vector<RunFile> inputs;
  for (const RunFile& f : input_files(description)) inputs.push_back(f);
  for (const LiveStep& s : a.steps) {
    if (s.kind == LiveStep::save_scene) check_output_target("--save-scene", s.value, inputs);
    if (s.kind == LiveStep::save_image || s.kind == LiveStep::screenshot) {
      check_output_target(s.kind == LiveStep::screenshot ? "--screenshot" : "--save-image", s.value,
                          inputs);
    }
    if (s.kind == LiveStep::save_image && !can_write_image(s.value)) {
      throw InputError("command line", "--save-image",
                       "an image file name raystep can write (.png, ...)", "\"" + s.value + "\"");
    }
  }
  LiveSession session(std::move(description), options, SceneMenu(a.scene, scenes_root()));
  for (const auto& w : session.live().warnings()) std::cerr << "warning: " << w << "\n";
  if (!have_x_display()) {
    std::cerr << "error: raystep-inspect --live needs an X display and there is none (DISPLAY is "
              << (std::getenv("DISPLAY") ? "unusable" : "not set")
              << "); to drive it without a screen run it under `xvfb-run -a`\n";
    return 1;
  }
  o.offscreen = !a.steps.empty();
  LiveWindow window(session, o);
  if (!o.offscreen) {
    window.run();
    return 0;
  }
  for (const LiveStep& s : a.steps) {
    switch (s.kind) {
      case LiveStep::press:
        window.press(s.value);
        break;
      case LiveStep::burst:
        std::cout << window.burst(split_keys(s.value)) << std::endl;
        break;
      case LiveStep::click: {
        const auto [x, y] = point_of(s.value);
        window.click(x, y);  // prints its line and the tree's panel
        break;
      }
      case LiveStep::drag: {
        const auto [x, y, dy] = drag_of(s.value);
        window.drag(x, y, dy);
        break;
      }
      case LiveStep::screenshot:
        window.screenshot(s.value);
        std::cout << "wrote " << s.value << std::endl;
        break;
      case LiveStep::save_scene:
        window.save_scene(s.value);
        break;
      case LiveStep::save_image:
        window.save_image(s.value);
        break;
      case LiveStep::print_panel:
        std::cout << window.panel_text() << std::flush;
        break;
    }
  }
  return 0;
}

}  // namespace raystep::inspect
