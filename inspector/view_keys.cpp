// The keys: one table says which keys there are, what each does and how it does it. key()
// looks a pressed key up in it, and the help (h) and docs/inspector.md are written from it, so
// the keys and their help cannot disagree.
#include <vtkProperty.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>

#include "layers.hpp"
#include "view_impl.hpp"

namespace raystep::inspect {

namespace {

using View = InspectorWindow::Impl;

// "layers: 1 meshes  2 rays  ...": what keys 1 to 9 show and hide, on two lines.
std::string layer_list() {
  std::string s = "layers:";
  for (int i = 0; i < View::kLayerCount; ++i)
    s += std::string(i == 0   ? " "
                     : i == 5 ? "\n        "
                              : "  ") +
         std::to_string(i + 1) + " " + View::kLayerNames[i];
  return s;
}

bool is_one_of(const std::string& k, std::initializer_list<const char*> names) {
  return std::any_of(names.begin(), names.end(), [&](const char* n) { return k == n; });
}

}  // namespace

const std::vector<KeyBinding>& key_table() {
  static const std::vector<KeyBinding> table = {
      {{"p", "Up"},
       "p / Up",
       "select the parent",
       [](View& v, const std::string&) { v.step("parent"); }},
      {{"c", "Down"},
       "c / Down",
       "select the first child",
       [](View& v, const std::string&) { v.step("child"); }},
      {{"n", "Right"},
       "n / Right",
       "select the next sibling",
       [](View& v, const std::string&) { v.step("next"); }},
      {{"b", "Left"},
       "b / Left",
       "select the previous sibling",
       [](View& v, const std::string&) { v.step("previous"); }},
      {{"Tab"},
       "Tab",
       "select the next ray by id",
       [](View& v, const std::string&) { v.step("tab"); }},
      {{"Escape"},
       "Esc",
       "deselect: back to the pixel's summary; in a region, then\nback to no pixel chosen",
       [](View& v, const std::string&) {
         if (!v.unchoose_pixel()) v.select(std::nullopt);
       }},
      // A tree of several pixels (--region): view_region.cpp.
      {{"period", "Next"},
       ". / PgDn",
       "a region: choose the next pixel (in the file's order)",
       [](View& v, const std::string&) { v.step_pixel(+1); }},
      {{"comma", "Prior"},
       ", / PgUp",
       "a region: choose the previous pixel",
       [](View& v, const std::string&) { v.step_pixel(-1); }},
      {{"w"},
       "w",
       "a region: the chosen pixel alone, or all the pixels",
       [](View& v, const std::string&) { v.toggle_whole(); }},
      {{"g"},
       "g",
       "generation filter: all, 0, 1, ...",
       [](View& v, const std::string&) {
         v.filter.generation =
             v.filter.generation >= v.max_generation() ? -1 : v.filter.generation + 1;
         v.rebuild();
       }},
      {{"k"},
       "k",
       "kind filter: all, primary, reflected, refracted, shadow",
       [](View& v, const std::string&) {
         v.filter.kind = v.filter.kind >= 3 ? -1 : v.filter.kind + 1;
         v.rebuild();
       }},
      {{"a"},
       "a",
       "sample filter (with --aa): all, 0 to 3",
       [](View& v, const std::string&) {
         const int n = static_cast<int>(v.pixel().samples.size());
         v.filter.sample = n <= 1 || v.filter.sample >= n - 1 ? -1 : v.filter.sample + 1;
         v.rebuild();
       }},
      {{"1", "2", "3", "4", "5", "6", "7", "8", "9"},
       "1 to 9",
       layer_list(),
       [](View& v, const std::string& k) {
         const int layer = k[0] - '1';
         v.shown[layer] = !v.shown[layer];
         if (layer == View::kImage && v.image.width() <= 0) v.shown[layer] = false;
         v.rebuild();
       }},
      {{"0"},
       "0",
       "the compared tree (--compare): shown, hidden",
       [](View& v, const std::string&) {
         v.show_compare = !v.show_compare;
         v.rebuild();
       }},
      {{"s"},
       "s",
       "spheres: tested by the rays shown, all (one level), none",
       [](View& v, const std::string&) {
         v.spheres = v.spheres == SphereMode::tested ? SphereMode::all
                     : v.spheres == SphereMode::all  ? SphereMode::none
                                                     : SphereMode::tested;
         if (v.spheres != SphereMode::none) v.shown[View::kSpheres] = !v.tree.spheres.empty();
         v.rebuild();
       }},
      {{"bracketleft", "bracketright"},
       "[ and ]",
       "sphere level down and up (spheres: all)",
       [](View& v, const std::string& k) {
         const int top = max_sphere_level(v.tree);
         v.sphere_level =
             std::clamp(v.sphere_level + (k == "bracketright" ? 1 : -1), 0, std::max(0, top));
         v.spheres = SphereMode::all;
         v.rebuild();
       }},
      {{"plus", "equal", "KP_Add", "minus", "underscore", "KP_Subtract"},
       "+ and -",
       "mesh opacity up and down",
       [](View& v, const std::string& k) {
         const double step = is_one_of(k, {"plus", "equal", "KP_Add"}) ? 0.1 : -0.1;
         vtkProperty* p = v.meshes->GetProperty();
         p->SetOpacity(std::clamp(p->GetOpacity() + step, 0.0, 1.0));
       }},
      {{"v"},
       "v",
       "view: camera, top, side, fit",
       [](View& v, const std::string&) {
         v.set_view(static_cast<ViewPreset>((static_cast<int>(v.view) + 1) % 4));
       }},
      {{"r"},
       "r",
       "fit this view again (to the framed ray, if f framed one)",
       [](View& v, const std::string&) { v.set_view(v.view); }},
      {{"f"},
       "f",
       "frame the selected ray and its subtree (none selected: all)",
       [](View& v, const std::string&) {
         v.focus = v.selected;
         v.rebuild();  // the arrows' size follows what is framed
         v.set_view(v.view);
       }},
      {{"z", "Z"},
       "z and Z",
       "zoom in and out around the free part's centre",
       [](View& v, const std::string& k) { v.zoom_view(k == "z" ? 1.25 : 0.8); }},
      {{"t", "u"},
       "t and u",
       "hide or show the panel (t), the status line (u)",
       [](View& v, const std::string& k) {
         const Overlay o = k == "t" ? Overlay::panel : Overlay::status;
         v.show_overlay(o, !v.overlay_on(o));
       }},
      {{"T", "U", "L", "I"},
       "T U L I",
       "move the panel (T), the status line (U), the legend (L)\nor the image (I) to the next "
       "corner",
       [](View& v, const std::string& k) {
         v.move_overlay(k == "T"   ? Overlay::panel
                        : k == "U" ? Overlay::status
                        : k == "L" ? Overlay::legend
                                   : Overlay::image);
       }},
      {{"x"},
       "x",
       "save a screenshot (raystep-inspect-N.png)",
       [](View& v, const std::string&) {
         // Past the files there are, so that no session overwrites another's.
         std::string name;
         do {
           name = "raystep-inspect-" + std::to_string(++v.screenshots) + ".png";
         } while (std::filesystem::exists(name));
         v.write_png(name);
         std::cout << "wrote " << name << std::endl;
       }},
      {{"h", "H", "question"},
       "h",
       "show or hide this help",
       [](View& v, const std::string&) { v.help = !v.help; }},
      {{"q", "Q"},
       "q",
       "quit",
       [](View& v, const std::string&) {
         if (v.interactor) v.interactor->TerminateApp();
       }},
  };
  return table;
}

std::string InspectorWindow::Impl::help_string() {
  std::string s =
      "raystep-inspect: keys and mouse\n"
      "\n"
      "left drag: turn   shift+left / middle drag: pan   wheel / right drag: zoom\n"
      "click a ray or hit point: select it and show its recorded fields\n"
      "click a pixel of the rendered image: trace it with the engine and show its tree\n";
  s += "\n";
  // The labels in one column as wide as the widest; a long "does" goes on under itself.
  size_t width = 0;
  for (const KeyBinding& b : key_table()) width = std::max(width, b.label.size() + 2);
  for (const KeyBinding& b : key_table()) {
    std::string label = b.label;
    label.resize(width, ' ');
    std::string does = b.does;
    for (size_t at = does.find('\n'); at != std::string::npos; at = does.find('\n', at + 1))
      does.insert(at + 1, width, ' ');
    s += label + does + "\n";
  }
  s.pop_back();  // the help ends without a line break, as the panel's text does
  return s;
}

void InspectorWindow::Impl::select(std::optional<NodeRef> r) {
  selected = r;
  rebuild();
}

void InspectorWindow::Impl::step(const std::string& how) {
  const PixelTree& p = pixel();
  if (!selected) {
    select(NodeRef{filter.sample < 0 ? 0 : filter.sample, 0});
    return;
  }
  const Sample& s = p.samples[selected->sample];
  const RayNode& n = s.rays[selected->id];
  if (how == "parent") {
    if (n.start.parent >= 0) select(NodeRef{selected->sample, n.start.parent});
  } else if (how == "child") {
    if (!n.children.empty()) select(NodeRef{selected->sample, n.children.front()});
  } else if (how == "next" || how == "previous") {
    if (n.start.parent < 0) return;
    const auto& sib = s.rays[n.start.parent].children;
    auto it = std::find(sib.begin(), sib.end(), n.id);
    if (it == sib.end()) return;
    const long i = it - sib.begin() + (how == "next" ? 1 : -1);
    if (i >= 0 && i < static_cast<long>(sib.size())) select(NodeRef{selected->sample, sib[i]});
  } else if (how == "tab") {
    NodeRef r = *selected;
    if (++r.id >= static_cast<int>(s.rays.size())) {
      r.id = 0;
      r.sample = (r.sample + 1) % static_cast<int>(p.samples.size());
    }
    select(r);
  }
}

int InspectorWindow::Impl::max_generation() {
  int m = 0;
  for (const Sample& s : pixel().samples)
    for (const RayNode& n : s.rays) m = std::max(m, n.start.generation);
  return m;
}

void InspectorWindow::Impl::key(const std::string& k) {
  for (const KeyBinding& b : key_table()) {
    if (std::find(b.keys.begin(), b.keys.end(), k) == b.keys.end()) continue;
    b.act(*this, k);
    if (interactor && interactor->GetDone()) return;  // q: the window is closing
    update_texts();
    if (interactor) window->Render();  // headless (--press), the next screenshot renders
    return;
  }
}

}  // namespace raystep::inspect
