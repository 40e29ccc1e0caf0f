#pragma once
// The live window of raystep-inspect --live (docs/live.md): the scene's rendered image filling
// the window, rendered again, coarse first, on every key; the status line, the light panel,
// the scene menu and the key help over it; a click traces a pixel and opens its tree in 3-D.
// Headless (under xvfb-run), the same window renders off screen and the hooks of main.cpp drive
// it, each waiting until the render is final. VTK stays inside live_window*.cpp and live_keys.cpp.
#include <memory>
#include <string>
#include <vector>

#include "live/live_session.hpp"

namespace raystep::inspect {

struct LiveWindowOptions {
  int width = 0, height = 0;  // 0: from the image's size
  bool offscreen = false;
};

// Every X key name the live window answers, from its key table (live_keys.cpp).
std::vector<std::string> live_key_names();

class LiveWindow {
 public:
  LiveWindow(LiveSession& session, const LiveWindowOptions& options);
  ~LiveWindow();

  // Headless: a key by its X key name ("Right", "F2", "plus"), a click at window pixel (x, y)
  // from the top-left corner (returns what it did: "traced pixel 120,80: 9 rays ..."), and the
  // hooks' saves; each waits until the render is final before it returns.
  void press(const std::string& key);
  // Keys pressed one after another without waiting, as fast fingers do: each cancels the render
  // the one before started. Returns "burst of N keys: M renders cancelled" once the last is final.
  std::string burst(const std::vector<std::string>& keys);
  std::string click(double x, double y);
  // A left drag from (x, y) by dy window pixels (down positive), as the mouse does it: every 12
  // pixels up steps the light's chosen field up once, down steps it down.
  void drag(double x, double y, double dy);
  void screenshot(const std::string& path);
  void save_scene(const std::string& path);
  void save_image(const std::string& path);
  // The status line, the light panel, and the help (h) or the menu (m) when shown.
  std::string panel_text() const;
  // The interactive loop; returns when q is pressed or the window is closed.
  void run();

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace raystep::inspect
