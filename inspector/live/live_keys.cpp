// The live window's keys: one table says which keys there are, what each does and how. key()
// looks a pressed key up in it, and the help (h) and docs/live.md's table are written from it,
// so the keys and their help cannot disagree (tests/inspector/live_keys_test.cpp checks the
// docs).
#include <algorithm>
#include <iostream>

#include "core/error.hpp"
#include "live/live_window_impl.hpp"

namespace raystep::inspect {

namespace {

using W = LiveWindow::Impl;

bool is(const std::string& k, std::initializer_list<const char*> names) {
  return std::any_of(names.begin(), names.end(), [&](const char* n) { return k == n; });
}

// A row of two keys that make one move, the first forwards (+1), the second back (-1).
#define LIVE_MOVE(first, second, label, does, what)                \
  LiveKey {                                                        \
    {first, second}, label, does, [](W& w, const std::string& k) { \
      const int sign = k == first ? 1 : -1;                        \
      w.change([&] { w.session.move(LiveMove::what, sign); });     \
    }                                                              \
  }

}  // namespace

const std::vector<LiveKey>& live_key_table() {
  static const std::vector<LiveKey> table = {
      // The camera (coursework §8; docs/camera.md).
      LIVE_MOVE("Right", "Left", "Right / Left", "turn the camera right / left", turn_right),
      LIVE_MOVE("Up", "Down", "Up / Down", "turn the camera up / down", turn_up),
      LIVE_MOVE("bracketright", "bracketleft", "] / [", "roll the camera clockwise / back", roll),
      LIVE_MOVE("d", "a", "d / a", "move the camera right / left", move_right),
      LIVE_MOVE("r", "f", "r / f", "move the camera up / down", move_up),
      LIVE_MOVE("w", "s", "w / s", "move the camera forward / back", move_forward),
      // The scene's objects, about the world's origin.
      LIVE_MOVE("x", "X", "x / X", "rotate the objects about OX (X: the other way)", rotate_x),
      LIVE_MOVE("y", "Y", "y / Y", "rotate the objects about OY (Y: the other way)", rotate_y),
      LIVE_MOVE("z", "Z", "z / Z", "rotate the objects about OZ (Z: the other way)", rotate_z),
      LIVE_MOVE("6", "4", "6 / 4", "move the objects along +x / -x", translate_x),
      LIVE_MOVE("8", "2", "8 / 2", "move the objects along +y / -y", translate_y),
      LIVE_MOVE("9", "3", "9 / 3", "move the objects along +z / -z", translate_z),
      LIVE_MOVE("greater", "less", "> / <", "scale the objects up / down", scale),
      {{"o"},
       "o",
       "the lights move with the objects: yes / no",
       [](W& w, const std::string&) { w.session.toggle_move_lights(); }},
      {{"period", "comma"},
       ". / ,",
       "steps twice / half as big (angle, distance, scale)",
       [](W& w, const std::string& k) {
         if (k == "period")
           w.session.coarser_steps();
         else
           w.session.finer_steps();
       }},
      // The render's options.
      {{"Next", "Prior"},
       "PgDn / PgUp",
       "the next / previous stage (primary ... hierarchies)",
       [](W& w, const std::string& k) {
         w.change([&] { w.session.next_stage(k == "Next" ? 1 : -1); });
       }},
      {{"A"},
       "A",
       "anti-aliasing (four rays a pixel) on / off",
       [](W& w, const std::string&) { w.change([&] { w.session.toggle_antialias(); }); }},
      {{"S"},
       "S",
       "shadow feelers on / off",
       [](W& w, const std::string&) { w.change([&] { w.session.toggle_shadows(); }); }},
      {{"t"},
       "t",
       "transparency model: refraction / simple",
       [](W& w, const std::string&) { w.change([&] { w.session.next_transparency(); }); }},
      {{"e", "E"},
       "e / E",
       "recursion depth one more / one less",
       [](W& w, const std::string& k) {
         w.change([&] { w.session.change_depth(k == "e" ? 1 : -1); });
       }},
      {{"c"},
       "c",
       "the next accelerator: auto, brute, spheres, bvh, embree",
       [](W& w, const std::string&) { w.change([&] { w.session.next_accelerator(); }); }},
      {{"i"},
       "i",
       "texture filter: mipmap / nearest",
       [](W& w, const std::string&) { w.change([&] { w.session.next_texture_filter(); }); }},
      {{"u", "U"},
       "u / U",
       "resolution doubled / halved",
       [](W& w, const std::string& k) {
         w.change([&] {
           if (!w.session.change_resolution(k == "u" ? 1 : -1))
             w.note = "the resolution stays: 16 pixels a side to the render's limits";
         });
       }},
      {{"k", "K"},
       "k / K",
       "screen distance h longer / shorter (narrower / wider view)",
       [](W& w, const std::string& k) {
         w.change([&] { w.session.change_screen_distance(k == "k" ? 1 : -1); });
       }},
      // The light panel.
      {{"l", "L"},
       "l / L",
       "choose the next / previous light",
       [](W& w, const std::string& k) {
         w.session.light_panel().next_light(k == "l" ? 1 : -1, w.session.description());
         w.light_panel = true;
       }},
      {{"n", "N"},
       "n / N",
       "choose the light's next / previous field",
       [](W& w, const std::string& k) {
         w.session.light_panel().next_field(k == "n" ? 1 : -1);
         w.light_panel = true;
       }},
      {{"plus", "equal", "KP_Add", "minus", "underscore", "KP_Subtract"},
       "+ / -",
       "step the light's chosen field up / down",
       [](W& w, const std::string& k) {
         const int sign = is(k, {"plus", "equal", "KP_Add"}) ? 1 : -1;
         w.change([&] {
           if (!w.session.step_light(sign)) w.note = "no light to change (Insert adds one)";
         });
       }},
      {{"Insert"},
       "Insert",
       "add a light at the origin (omni, intensity 1)",
       [](W& w, const std::string&) { w.change([&] { w.session.add_light(); }); }},
      {{"Delete"},
       "Delete",
       "delete the chosen light",
       [](W& w, const std::string&) {
         w.change([&] {
           if (!w.session.delete_light()) w.note = "no light to delete";
         });
       }},
      {{"b"},
       "b",
       "the light panel and the chosen light's drawing: hidden / shown",
       [](W& w, const std::string&) { w.light_panel = !w.light_panel; }},
      // The scene menu.
      {{"m", "M"},
       "m / M",
       "open the next / previous scene of the menu",
       [](W& w, const std::string& k) {
         w.change([&] { w.session.next_scene(k == "m" ? 1 : -1); });
         w.menu = true;
       }},
      {{"asterisk", "KP_Multiply", "slash", "KP_Divide"},
       "* / /",
       "random triangles: twice / half as many",
       [](W& w, const std::string& k) {
         w.change([&] {
           if (!w.session.scale_triangles(is(k, {"asterisk", "KP_Multiply"}) ? 1 : -1))
             w.note = "* and / change the random triangles (m opens them)";
         });
       }},
      // The window.
      {{"Escape"},
       "Esc",
       "close the pixels' 3-D views, the menu and the help",
       [](W& w, const std::string&) {
         w.trees.close_all();
         w.menu = w.help = false;
       }},
      {{"F2"},
       "F2",
       "save the scene (raystep-live-N.json, as --save-scene)",
       [](W& w, const std::string&) {
         const std::string path = next_free_name("raystep-live", ".json");
         w.session.save_scene("F2", path);
         w.note = "wrote " + path;
         std::cout << w.note << std::endl;
       }},
      {{"F3"},
       "F3",
       "save the image when final (raystep-live-N.png)",
       [](W& w, const std::string&) {
         const std::string path = next_free_name("raystep-live", ".png");
         if (w.final)
           w.save_image_now("F3", path);
         else
           w.image_saves.push_back(path);
       }},
      {{"h", "H", "question"},
       "h",
       "show or hide this help",
       [](W& w, const std::string&) { w.help = !w.help; }},
      {{"q", "Q"},
       "q",
       "quit",
       [](W& w, const std::string&) {
         w.quit = true;
         if (w.interactor) w.interactor->TerminateApp();
       }},
  };
  return table;
}

std::vector<std::string> live_key_names() {
  std::vector<std::string> names;
  for (const LiveKey& b : live_key_table()) names.insert(names.end(), b.keys.begin(), b.keys.end());
  return names;
}

std::string LiveWindow::Impl::help_string() {
  std::string s =
      "raystep-inspect --live: keys and mouse\n"
      "\n"
      "click a pixel: trace it and open its tree in 3-D\n"
      "drag up / down: step the light's chosen field up / down (every 12 pixels)\n"
      "\n";
  size_t width = 0;
  for (const LiveKey& b : live_key_table()) width = std::max(width, b.label.size() + 2);
  for (const LiveKey& b : live_key_table()) {
    std::string label = b.label;
    label.resize(width, ' ');
    s += label + b.does + "\n";
  }
  s.pop_back();
  return s;
}

void LiveWindow::Impl::key(const std::string& k) {
  for (const LiveKey& b : live_key_table()) {
    if (std::find(b.keys.begin(), b.keys.end(), k) == b.keys.end()) continue;
    const bool menu_key = b.label == "m / M" || b.label == "* / /";
    note.clear();
    try {
      b.act(*this, k);
    } catch (const std::exception& e) {  // a save refused, a scene that does not load
      note = std::string("error: ") + e.what();
      std::cerr << note << std::endl;
    }
    if (!menu_key && b.label != "h") menu = false;
    if (quit) return;
    layout();
    update_texts();
    window->Render();
    return;
  }
}

}  // namespace raystep::inspect
