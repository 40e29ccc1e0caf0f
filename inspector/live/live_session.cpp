#include "live/live_session.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "accel/factory.hpp"
#include "core/error.hpp"
#include "core/output_target.hpp"
#include "scene/limits.hpp"
#include "scene/run_files.hpp"
#include "scene/scene_json.hpp"

namespace raystep::inspect {

namespace {

constexpr int kMinSide = 16;

template <class T, std::size_t N>
T next_in(const NameTable<T, N>& table, T value, int by = 1) {
  int at = 0;
  for (size_t i = 0; i < N; ++i)
    if (table[i].value == value) at = static_cast<int>(i);
  const int n = static_cast<int>(N);
  return table[((at + by) % n + n) % n].value;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

}  // namespace

LiveSession::LiveSession(SceneDescription description, const RenderOptions& options, SceneMenu menu)
    : start_options_(options), menu_(std::move(menu)) {
  open(std::move(description));
}

void LiveSession::open(SceneDescription description) {
  RenderOptions options = live_ ? live_->options() : start_options_;
  auto next = std::make_unique<LiveScene>(std::move(description), options);
  next->prepare();  // bad input throws here, before the scene shown is replaced
  live_ = std::move(next);
  steps_ = LiveSteps::for_scene(live_->scene());
  panel_.fit(live_->description());
  if (panel_.chosen() < 0) panel_.choose(0, live_->description());
}

void LiveSession::move(LiveMove m, int direction) {
  SceneMoves moves = step_moves(m, direction, steps_);
  moves.move_lights = move_lights_;
  live_->move(moves);
}

void LiveSession::next_stage(int by) {
  RenderOptions& o = live_->options();
  const int s =
      std::clamp(static_cast<int>(o.stage) + by, 0, static_cast<int>(kStageNames.size()) - 1);
  o.stage = static_cast<Stage>(s);
  live_->changed(LiveScene::Change::options);
}

void LiveSession::toggle_antialias() {
  live_->options().antialias = !live_->options().antialias;
  live_->changed(LiveScene::Change::options);
}

void LiveSession::toggle_shadows() {
  live_->options().shadows = !live_->options().shadows;
  live_->changed(LiveScene::Change::options);
}

void LiveSession::next_transparency() {
  RenderOptions& o = live_->options();
  o.transparency = next_in(kTransparencyNames, o.transparency);
  live_->changed(LiveScene::Change::options);
}

void LiveSession::change_depth(int by) {
  RenderOptions& o = live_->options();
  o.depth = std::clamp(o.depth + by, 0, limits::kMaxDepth);
  live_->changed(LiveScene::Change::options);
}

void LiveSession::next_accelerator() {
  RenderOptions& o = live_->options();
  o.accel = next_in(kAccelNames, o.accel);
  if (o.accel == AccelKind::embree && !have_embree()) o.accel = next_in(kAccelNames, o.accel);
  live_->changed(LiveScene::Change::options);
}

void LiveSession::next_texture_filter() {
  RenderOptions& o = live_->options();
  o.texture_filter = next_in(kTextureFilterNames, o.texture_filter);
  live_->changed(LiveScene::Change::options);
}

bool LiveSession::change_resolution(int by) {
  CameraDescription& c = description().camera;
  const int64_t w = by > 0 ? int64_t{c.width} * 2 : c.width / 2;
  const int64_t h = by > 0 ? int64_t{c.height} * 2 : c.height / 2;
  if (std::min(w, h) < kMinSide || std::max(w, h) > limits::kMaxImageSide ||
      w * h > limits::kMaxImagePixels)
    return false;
  c.width = static_cast<int>(w);
  c.height = static_cast<int>(h);
  live_->changed(LiveScene::Change::camera);
  return true;
}

void LiveSession::change_screen_distance(int by) {
  CameraDescription& c = description().camera;
  c.screen_distance = by > 0 ? c.screen_distance * steps_.scale : c.screen_distance / steps_.scale;
  live_->changed(LiveScene::Change::camera);
}

bool LiveSession::step_light(int sign) {
  if (!panel_.step(description(), sign, steps_.distance, steps_.degrees)) return false;
  live_->changed(LiveScene::Change::lights);
  return true;
}

void LiveSession::add_light() { panel_.choose(live_->add_light(), description()); }

bool LiveSession::delete_light() {
  if (panel_.chosen() < 0) return false;
  live_->delete_light(panel_.chosen());
  panel_.fit(description());
  return true;
}

void LiveSession::next_scene(int by) {
  const int was = menu_.current();
  menu_.step(by);
  try {
    open(menu_.load());
  } catch (...) {
    menu_.step(was - menu_.current());
    throw;
  }
}

bool LiveSession::scale_triangles(int by) {
  if (!menu_.random_triangles()) return false;
  menu_.scale_triangles(by);
  open(menu_.load());
  return true;
}

void LiveSession::save_scene(const std::string& option, const std::string& path) const {
  std::vector<RunFile> inputs;
  for (const RunFile& f : input_files(description()))
    if (!f.path.empty()) inputs.push_back(f);
  check_output_target(option, path, inputs);
  save_scene_description(path, description());
}

void LiveSession::save_image(const std::string& option, const std::string& path,
                             const Image& image) const {
  std::vector<RunFile> inputs;
  for (const RunFile& f : input_files(description()))
    if (!f.path.empty()) inputs.push_back(f);
  check_output_target(option, path, inputs);
  if (!can_write_image(path)) {
    throw InputError("command line", option, "an image file name raystep can write (.png, ...)",
                     "\"" + path + "\"");
  }
  write_image(path, image);
}

std::string LiveSession::status() const {
  const RenderOptions& o = options();
  const CameraDescription& c = description().camera;
  std::string s =
      menu_.label() + "  " + std::to_string(c.width) + "x" + std::to_string(c.height) + "\n";
  s += std::string("stage ") + stage_name(o.stage) + "  depth " + std::to_string(o.depth) +
       "  aa " + (o.antialias ? "on" : "off") + "  shadows " + (o.shadows ? "on" : "off") +
       "  transparency " + transparency_name(o.transparency) + "\naccel " + accel_name(o.accel) +
       "  textures " + texture_filter_name(o.texture_filter) + "  screen distance " +
       number(c.screen_distance) + "\n";
  s += "step " + number(steps_.degrees) + " deg, x" + number(steps_.scale) + ", " +
       number(steps_.distance) + "  lights move with the scene: " + (move_lights_ ? "yes" : "no");
  return s;
}

std::string next_free_name(const std::string& prefix, const std::string& extension) {
  for (int n = 1;; ++n) {
    const std::string name = prefix + "-" + std::to_string(n) + extension;
    if (!std::filesystem::exists(name)) return name;
  }
}

}  // namespace raystep::inspect
