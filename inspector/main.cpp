// raystep-inspect: a pixel's ray tree in 3-D (docs/inspector.md). Reads the JSON that
// `raystep trace` writes, loads the scene it names with the engine, and shows the rays, hit
// points, normals, lights, camera and bounding spheres; clicking the rendered image traces
// another pixel. Headless: --screenshot and --export-vtp. With --compare, a second tree of the
// same pixel (the student's) is drawn over the first in its own style. With --live SCENE, the
// original program's interactive window instead (docs/live.md, inspector/live/).

#include <vtkVersionMacros.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string_view>
#include <tuple>

#include "command_line_errors.hpp"
#include "core/error.hpp"
#include "core/output_target.hpp"
#include "core/version.hpp"
#include "core/whole_number.hpp"
#include "display.hpp"
#include "export_vtp.hpp"
#include "live/live_main.hpp"
#include "render/stage.hpp"
#include "scene_link.hpp"
#include "stage_timing.hpp"
#include "trace/tree_reader.hpp"
#include "tree_compare.hpp"
#include "view.hpp"

namespace {

using namespace raystep;
using namespace raystep::inspect;

constexpr int kExitBadInput = 2;

struct Args {
  std::string tree;
  std::string scene;
  int pixel_index = 0;
  bool pixel_index_given = false;  // a region is shown whole, with this pixel chosen
  std::string trace_pixel;
  std::string screenshot;
  std::vector<std::string> screenshots;  // as given: one, or with --live one per point in time
  std::string size = "1280x800";
  std::string view = name_in(kViewPresetNames, ViewPreset::fit);
  std::string export_vtp;
  double opacity = 0.3;
  std::string spheres = name_in(kSphereModeNames, SphereMode::tested);
  int sphere_level = 1;
  std::string image;
  bool no_image = false;
  std::string select;
  int generation = -1;
  std::string kind = "all";
  std::vector<std::string> click_at;
  std::vector<std::string> press;
  bool print_screen = false;
  bool print_panel = false;
  std::string compare;
  std::string compare_label = "yours";
  std::string focus;
  double zoom = 1.0;
  std::vector<std::string> hide;
  std::string label = "the engine's";
  // --live SCENE (docs/live.md) and its hooks; run_live takes them in the command line's order.
  std::string live;
  std::string stage;
  std::vector<std::string> save_scene, save_image, burst, drag;
};

// The live mode's hooks in the order they were given (CLI11 records each occurrence).
LiveArgs live_args(const CLI::App& app, const Args& a) {
  LiveArgs l;
  l.scene = a.live;
  l.size = app.count("--size") > 0 ? a.size : "";
  l.stage = a.stage;
  size_t press = 0, burst = 0, click = 0, drag = 0, save_scene = 0, save_image = 0, shot = 0;
  for (const CLI::Option* o : app.parse_order()) {
    // check_name, not get_name: the hooks are in the hidden group, whose names read "".
    auto name_is = [&](const char* name) { return o->check_name(name); };
    if (name_is("--press") && press < a.press.size())
      l.steps.push_back({LiveStep::press, a.press[press++]});
    else if (name_is("--burst") && burst < a.burst.size())
      l.steps.push_back({LiveStep::burst, a.burst[burst++]});
    else if (name_is("--drag") && drag < a.drag.size())
      l.steps.push_back({LiveStep::drag, a.drag[drag++]});
    else if (name_is("--click-at") && click < a.click_at.size())
      l.steps.push_back({LiveStep::click, a.click_at[click++]});
    else if (name_is("--save-scene") && save_scene < a.save_scene.size())
      l.steps.push_back({LiveStep::save_scene, a.save_scene[save_scene++]});
    else if (name_is("--save-image") && save_image < a.save_image.size())
      l.steps.push_back({LiveStep::save_image, a.save_image[save_image++]});
    else if (name_is("--screenshot") && shot < a.screenshots.size())
      l.steps.push_back({LiveStep::screenshot, a.screenshots[shot++]});
    else if (name_is("--print-panel"))
      l.steps.push_back({LiveStep::print_panel, ""});
  }
  return l;
}

// --kind: "all", or one kind of ray.
std::vector<std::string> kind_choices() {
  std::vector<std::string> choices = {"all"};
  for (const auto& name : ray_kind_names()) choices.push_back(name);
  return choices;
}

// "A<separator>B", two whole numbers.
std::pair<int64_t, int64_t> parse_pair(const std::string& option, const std::string& text,
                                       char separator, const char* what) {
  const auto at = text.find(separator);
  const auto a = parse_whole_number(std::string_view(text).substr(0, at));
  const auto b = at == std::string::npos
                     ? std::nullopt
                     : parse_whole_number(std::string_view(text).substr(at + 1));
  if (!a || !b) throw InputError("command line", option, what, "\"" + text + "\"");
  return {*a, *b};
}

std::pair<double, double> parse_point(const std::string& option, const std::string& text) {
  double a = 0, b = 0;
  char sep = 0, extra = 0;
  // std::isfinite: sscanf reads "nan" and "inf" as numbers.
  if (std::sscanf(text.c_str(), "%lf %c %lf %c", &a, &sep, &b, &extra) != 3 || sep != ',' ||
      !std::isfinite(a) || !std::isfinite(b)) {
    throw InputError("command line", option, "X,Y (window pixels from the top-left corner)",
                     "\"" + text + "\"");
  }
  return {a, b};
}

// CLI::Range lets NaN through (every comparison with NaN is false); this does not.
CLI::Validator finite_range(double min, double max) {
  const std::string range = "from " + std::to_string(min) + " to " + std::to_string(max);
  return CLI::Validator(
      [min, max, range](std::string& input) -> std::string {
        double value = 0;
        const bool inside = CLI::detail::lexical_cast(input, value) && value >= min && value <= max;
        return inside ? "" : "expected a number " + range + ", found " + input;
      },
      "NUMBER " + range);
}

// --select and --focus: a ray of the shown pixel, "ID" or "SAMPLE:ID" (with --aa).
NodeRef ray_of(const std::string& option, const std::string& text, const PixelTree& p) {
  int64_t sample = 0, id = 0;
  if (text.find(':') == std::string::npos) {
    const auto only = parse_whole_number(text);
    if (!only)
      throw InputError("command line", option, "a ray id, or SAMPLE:ID", "\"" + text + "\"");
    id = *only;
  } else {
    std::tie(sample, id) = parse_pair(option, text, ':', "a ray id, or SAMPLE:ID");
  }
  if (sample < 0 || sample >= static_cast<int64_t>(p.samples.size()) || id < 0 ||
      id >= static_cast<int64_t>(p.samples[sample].rays.size())) {
    throw InputError("command line", option, "a ray of the pixel's tree", "\"" + text + "\"");
  }
  return NodeRef{static_cast<int>(sample), static_cast<int>(id)};
}

int run(const Args& a) {
  // Every option's text first, before the files are read or a display is needed.
  std::vector<std::pair<double, double>> clicks;
  for (const auto& c : a.click_at) clicks.push_back(parse_point("--click-at", c));
  StageTiming timing;  // RAYSTEP_INSPECT_TIMING=1 prints each stage's time and memory
  TreeFile tree = read_tree_file(a.tree);
  timing.done("read tree");
  if (a.pixel_index < 0 || a.pixel_index >= static_cast<int>(tree.pixels.size())) {
    throw InputError(
        "command line", "--pixel-index",
        "a pixel of " + a.tree + " (0 to " + std::to_string(tree.pixels.size() - 1) + ")",
        std::to_string(a.pixel_index));
  }
  ViewOptions o;
  const auto [w, h] = parse_pair("--size", a.size, 'x', "WxH (two whole numbers, e.g. 1280x800)");
  if (w < 200 || h < 150 || w > 8192 || h > 8192) {
    throw InputError("command line", "--size", "a size from 200x150 to 8192x8192", a.size);
  }
  o.width = static_cast<int>(w);
  o.height = static_cast<int>(h);
  o.view = *value_in(kViewPresetNames, a.view);  // one_of has checked the names
  o.opacity = a.opacity;
  o.spheres = *value_in(kSphereModeNames, a.spheres);
  if (o.spheres == SphereMode::all && tree.sphere_content != SphereTreeContent::all &&
      tree.sphere_count > 0) {
    std::cerr << "note: " << a.tree << " lists "
              << (tree.sphere_content == SphereTreeContent::none ? "none" : "only the tested")
              << " of the sphere tree's " << tree.sphere_count
              << " spheres; --spheres all shows those it has (trace with --sphere-tree all for "
                 "the whole tree)\n";
  }
  o.sphere_level = a.sphere_level;
  o.filter.generation = a.generation;
  // --kind all leaves the filter at -1, every kind.
  if (const auto kind = parse_ray_kind(a.kind)) o.filter.kind = static_cast<int>(*kind);

  const std::string scene_path = find_scene(tree, a.scene);
  // The screenshot may not replace any file the run reads, nor anything but a regular file.
  if (!a.screenshot.empty()) {
    std::vector<RunFile> inputs = {{a.tree, "the ray-tree file"}, {scene_path, "the scene file"}};
    if (!a.compare.empty()) inputs.push_back({a.compare, "the --compare tree"});
    if (!a.image.empty()) inputs.push_back({a.image, "the --image picture"});
    check_output_target("--screenshot", a.screenshot, inputs);
  }
  std::vector<std::string> warnings;
  Scene scene = load_scene_for(tree, scene_path, &warnings);
  for (const auto& message : warnings) std::cerr << "warning: " << message << "\n";
  PixelTracer tracer(scene, tree);
  timing.done("load scene");

  int pixel_index = a.pixel_index;
  if (!a.trace_pixel.empty()) {
    const auto [x, y] = parse_pair("--trace-pixel", a.trace_pixel, ',', "X,Y (two whole numbers)");
    if (x < 0 || y < 0 || x >= tree.camera.width || y >= tree.camera.height) {
      throw InputError("command line", "--trace-pixel " + a.trace_pixel,
                       "a pixel inside the " + std::to_string(tree.camera.width) + "x" +
                           std::to_string(tree.camera.height) + " image",
                       std::to_string(x) + "," + std::to_string(y));
    }
    tree.pixels.push_back(tracer.trace(static_cast<int>(x), static_cast<int>(y)));
    pixel_index = static_cast<int>(tree.pixels.size()) - 1;
  }
  for (const auto& note : tracer.notes()) std::cerr << "note: " << note << "\n";

  // The second tree: read and checked like the first, against the same scene, at the same pixel.
  std::optional<Comparison> comparison;
  if (!a.compare.empty()) {
    TreeFile second = read_tree_file(a.compare);
    std::vector<std::string> second_warnings;
    load_scene_for(second, scene_path, &second_warnings);
    for (const auto& message : second_warnings) std::cerr << "warning: " << message << "\n";
    comparison =
        match_comparison(tree, tree.pixels[pixel_index], std::move(second), a.compare_label);
    comparison->first_label = a.label;
    std::cout << "compared with " << comparison->label << " (" << a.compare << "), pixel "
              << comparison->x << "," << comparison->y << ":\n";
    for (const auto& o : comparison->options) std::cout << "  " << o << "\n";
    std::cout << describe_difference(comparison->difference, comparison->label, a.label) << "\n";
    o.compare = &*comparison;
  }

  o.choose_pixel = a.pixel_index_given;
  if (!a.select.empty()) o.select = ray_of("--select", a.select, tree.pixels[pixel_index]);
  if (!a.focus.empty()) o.focus = ray_of("--focus", a.focus, tree.pixels[pixel_index]);
  o.zoom = a.zoom;
  for (const auto& name : a.hide) o.hide[static_cast<int>(*value_in(kOverlayNames, name))] = true;

  if (!a.export_vtp.empty()) {
    const VtpExport e = export_vtp(a.export_vtp, tree, scene);  // every pixel, not only the shown
    for (const auto& f : e.files) std::cout << "wrote " << f.path << ": " << f.cells << " cells\n";
    std::cout << "wrote " << e.index << ": the " << e.files.size()
              << " files above as blocks (open it in ParaView)\n";
  }
  const bool headless = !a.screenshot.empty() || !a.click_at.empty() || a.print_screen ||
                        !a.press.empty() || a.print_panel;
  if (!a.export_vtp.empty() && !headless) return 0;

  Image image;
  if (!a.image.empty()) image = read_render(a.image, tree);  // bad input before the display
  if (!have_x_display()) {
    std::cerr << "error: raystep-inspect needs an X display and there is none (DISPLAY is "
              << (std::getenv("DISPLAY") ? "unusable" : "not set")
              << "); for screenshots without a screen run it under `xvfb-run -a`, or use "
                 "--export-vtp alone\n";
    return 1;
  }

  if (image.width() == 0 && !a.no_image) image = tracer.preview(480);
  timing.done("preview");
  o.show_image = image.width() > 0;
  o.offscreen = headless;

  InspectorWindow window(tree, scene, tracer, image, pixel_index, o);
  timing.done("build view");
  if (headless) {
    for (const auto& k : a.press) window.press(k);
    for (const auto& [x, y] : clicks) std::cout << window.click(x, y) << "\n";
    if (!a.click_at.empty() || a.print_panel) std::cout << "--- panel\n" << window.panel_text();
    if (a.print_panel && !window.help_text().empty())
      std::cout << "--- help\n" << window.help_text() << "\n";
    if (a.print_screen) std::cout << window.describe_screen();
    if (!a.screenshot.empty()) {
      window.screenshot(a.screenshot);
      timing.done("first frame");
      std::cout << "wrote " << a.screenshot << "\n";
    }
    // Done: the system takes the memory back at once, where freeing a big tree's rays and
    // VTK's objects one by one took seconds. Nothing is left to write but what is buffered.
    // (The AddressSanitizer build frees everything, so that its leak check still runs.)
#ifndef __SANITIZE_ADDRESS__
    std::cout.flush();
    std::cerr.flush();
    std::_Exit(0);
#endif
    return 0;
  }
  window.run();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "raystep-inspect: a pixel's ray tree in 3-D (docs/inspector.md), or with --live a scene "
      "whose image follows the keys (docs/live.md)"};
  app.set_version_flag(
      "--version",
      [] {
        return version_text("raystep-inspect", {{"CLI11", CLI11_VERSION}, {"VTK", VTK_VERSION}});
      },
      "Print the version of raystep and of the libraries it uses, and exit");
  Args a;
  app.add_option("tree", a.tree, "Ray-tree JSON written by `raystep trace`");
  app.add_option("--live", a.live,
                 "Open this scene live: move the camera, the scene and the lights, switch stages "
                 "and options, and watch the image follow (docs/live.md); no TREE.json");
  app.add_option("--stage", a.stage, "With --live: the stage to start at (default shadows)")
      ->check(cli::one_of(stage_names()));
  app.add_option("--save-scene", a.save_scene,
                 "With --live, headless: save the scene as it is now (as raystep's --save-scene)");
  app.add_option("--save-image", a.save_image,
                 "With --live, headless: save the final image (as raystep render -o)");
  app.add_option("--scene", a.scene, "Scene file (default: the one the tree names)");
  app.add_option("--pixel-index", a.pixel_index,
                 "Which of the tree's pixels to choose (0 = the first); a tree of several is "
                 "shown whole")
      ->capture_default_str();
  app.add_option("--trace-pixel", a.trace_pixel,
                 "Trace pixel X,Y with the engine and show it (as a click on the image)");
  app.add_option("--screenshot", a.screenshots,
                 "Render to this PNG without a window and exit (with --live: repeatable, each "
                 "written when its turn comes)");
  app.add_option("--size", a.size, "Window or screenshot size WxH")->capture_default_str();
  app.add_option("--view", a.view, "Camera preset")
      ->check(cli::one_of(names_in(kViewPresetNames)))
      ->capture_default_str();
  app.add_option("--export-vtp", a.export_vtp,
                 "Write every pixel's rays (with their weights, t and contributions), hits, "
                 "spheres, meshes, camera, lights as .vtp files here, and ray-tree.vtm that lists "
                 "them");
  app.add_option("--opacity", a.opacity, "Mesh opacity")
      ->check(finite_range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--spheres", a.spheres,
                 "Bounding spheres: tested (by the rays shown), all (one level), none")
      ->check(cli::one_of(names_in(kSphereModeNames)))
      ->capture_default_str();
  app.add_option("--sphere-level", a.sphere_level,
                 "The sphere tree's level shown with --spheres all")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app.add_option("--image", a.image,
                 "The rendered image to show (default: a small render made here)");
  app.add_flag("--no-image", a.no_image, "Show no rendered image (and render none)");
  app.add_option("--select", a.select, "Select this ray at start: ID, or SAMPLE:ID with --aa");
  app.add_option("--generation", a.generation, "Show only rays of this generation")
      ->check(CLI::Range(0, 1000));
  app.add_option("--kind", a.kind, "Show only rays of this kind")
      ->check(cli::one_of(kind_choices()))
      ->capture_default_str();
  app.add_option("--focus", a.focus,
                 "Fit the view to this ray and its subtree: ID, or SAMPLE:ID with --aa (key f)");
  app.add_option("--zoom", a.zoom, "After the fit, this many times closer (keys z and Z)")
      ->check(finite_range(0.05, 100.0))
      ->capture_default_str();
  app.add_option("--hide", a.hide,
                 "Hide these overlays: panel, status, legend, image (keys t u 8 9)")
      ->delimiter(',')
      ->check(cli::one_of(names_in(kOverlayNames)));
  app.add_option("--compare", a.compare,
                 "A second ray tree of the same pixel (yours), drawn over the first, dashed");
  app.add_option("--compare-label", a.compare_label, "What the legend calls the second tree")
      ->capture_default_str();
  app.add_option("--label", a.label, "What the comparison calls the first tree")
      ->capture_default_str();
  // For tests: programmatic clicks and the projected positions of what is drawn.
  app.add_option("--click-at", a.click_at,
                 "Click at window pixel X,Y (from the top-left), headless")
      ->group("");
  app.add_option("--press", a.press, "Press this key (X key name), headless, before the clicks")
      ->group("");
  app.add_option("--burst", a.burst,
                 "With --live: press these keys (comma-separated) without waiting, headless")
      ->group("");
  app.add_option("--drag", a.drag,
                 "With --live: a left drag X,Y,DY (down DY pixels; negative: up), headless")
      ->group("");
  app.add_flag("--print-panel", a.print_panel,
               "Print the panel's text (and the help when shown), headless")
      ->group("");
  app.add_flag("--print-screen", a.print_screen,
               "Print the drawn segments' window positions, headless")
      ->group("");
  try {
    app.parse(argc, argv);
    a.pixel_index_given = app.count("--pixel-index") > 0;
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    // In the words of raystep's errors, with a did-you-mean (cli/command_line_errors.hpp).
    std::cerr << "error: " << cli::command_line_error(e, app, "raystep-inspect") << "\n";
    return kExitBadInput;
  }
  try {
    if (!a.live.empty()) {
      if (!a.tree.empty())
        throw InputError("command line", "--live", "a scene and no TREE.json",
                         "\"" + a.tree + "\"");
      return run_live(live_args(app, a));
    }
    if (a.tree.empty())
      throw InputError("command line", "TREE.json", "a ray-tree file (or --live SCENE)", "none");
    if (a.screenshots.size() > 1)
      throw InputError("command line", "--screenshot", "one screenshot (several only with --live)",
                       std::to_string(a.screenshots.size()));
    if (!a.screenshots.empty()) a.screenshot = a.screenshots.front();
    for (const char* live_only : {"--stage", "--save-scene", "--save-image", "--burst", "--drag"}) {
      if (app.count(live_only) > 0)
        throw InputError("command line", live_only, "--live SCENE beside it", "no --live");
    }
    return run(a);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
