// raystep-inspect --live in its real event loop (docs/live.md), not the headless hooks: the
// program is started with a window on the display there is (the suite runs under xvfb-run),
// and X events are sent to that window as a person's keys and clicks would arrive. It checks
// what only the loop does: the repeating timer that takes the render's passes, a key handled
// while it runs, the click that opens the pixel's tree in a second process, Esc that closes it,
// q that ends the loop. Skipped without a display.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "support/paths.hpp"

// Last: Xlib's macros (None, Bool, Status, ...) would break the headers above.
#include <X11/Xlib.h>

namespace raystep {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// The window whose name starts with `name`.
Window find_window(Display* d, Window w, const char* name) {
  char* n = nullptr;
  if (XFetchName(d, w, &n) && n) {
    const bool same = std::strncmp(n, name, std::strlen(name)) == 0;
    XFree(n);
    if (same) return w;
  }
  Window root = 0, parent = 0, *children = nullptr;
  unsigned int count = 0;
  if (!XQueryTree(d, w, &root, &parent, &children, &count)) return 0;
  Window found = 0;
  for (unsigned i = 0; i < count && !found; ++i) found = find_window(d, children[i], name);
  if (children) XFree(children);
  return found;
}

void send_key(Display* d, Window w, const char* keysym) {
  XEvent e;
  std::memset(&e, 0, sizeof e);
  e.type = KeyPress;
  e.xkey.window = w;
  e.xkey.keycode = XKeysymToKeycode(d, XStringToKeysym(keysym));
  e.xkey.same_screen = True;
  XSendEvent(d, w, True, KeyPressMask, &e);
  e.type = KeyRelease;
  XSendEvent(d, w, True, KeyReleaseMask, &e);
  XFlush(d);
}

void send_click(Display* d, Window w, int x, int y) {
  for (int type : {ButtonPress, ButtonRelease}) {
    XEvent e;
    std::memset(&e, 0, sizeof e);
    e.type = type;
    e.xbutton.window = w;
    e.xbutton.x = x;
    e.xbutton.y = y;
    e.xbutton.button = Button1;
    e.xbutton.same_screen = True;
    XSendEvent(d, w, True, type == ButtonPress ? ButtonPressMask : ButtonReleaseMask, &e);
  }
  XFlush(d);
}

bool wait_for(const std::function<bool()>& done, std::chrono::seconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(50ms);
  }
  return done();
}

std::string text_of(const std::string& path) { return test::read_all(path); }

TEST(LiveLoop, KeysAClickEscAndQuitArriveThroughTheEventLoop) {
  Display* d = XOpenDisplay(nullptr);
  if (!d) GTEST_SKIP() << "no X display (run under xvfb-run)";
  const std::string dir = test::output_dir("LiveLoop");
  const std::string out = dir + "/out.txt";
  const std::string scene = test::source_path("lessons/01-primary-rays/scene.json");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // The saves of F2 land in the current folder.
    if (chdir(dir.c_str()) != 0) _exit(127);
    FILE* f = std::freopen(out.c_str(), "w", stdout);
    if (!f || dup2(fileno(stdout), 2) < 0) _exit(127);
    const std::string program = test::bin_path("raystep-inspect");
    execl(program.c_str(), program.c_str(), "--live", scene.c_str(), "--size", "640x480",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  Window w = 0;
  wait_for(
      [&] { return (w = find_window(d, DefaultRootWindow(d), "raystep-inspect --live")) != 0; },
      30s);
  ASSERT_NE(w, 0u) << text_of(out);
  // An event sent before the window has asked for its kind is dropped, and how soon it asks
  // depends on the machine's load: so the first keys are sent again until they arrive.
  const std::string saved = dir + "/raystep-live-1.json";
  bool arrived = false;
  for (int attempt = 0; attempt < 10 && !arrived; ++attempt) {
    std::this_thread::sleep_for(500ms);
    send_key(d, w, "Right");
    send_key(d, w, "F2");
    arrived = wait_for([&] { return fs::exists(saved); }, 3s);
  }
  ASSERT_TRUE(arrived) << text_of(out);
  nlohmann::json moved;
  std::ifstream(saved) >> moved;
  EXPECT_FALSE(moved["camera"].contains("look_at")) << moved["camera"].dump();  // turned

  // The image (320x240) fills 640x480 twice over: window pixel 320,300 is image pixel 160,150.
  send_click(d, w, 320, 300);
  ASSERT_TRUE(wait_for(
      [&] { return text_of(out).find("traced pixel 160,150: ") != std::string::npos; }, 30s))
      << text_of(out);
  // The tree opens in a window of its own, which Esc closes.
  Window tree = 0;
  wait_for([&] { return (tree = find_window(d, DefaultRootWindow(d), "raystep-inspect: ")) != 0; },
           30s);
  EXPECT_NE(tree, 0u) << text_of(out);
  send_key(d, w, "Escape");
  EXPECT_TRUE(wait_for(
      [&] { return find_window(d, DefaultRootWindow(d), "raystep-inspect: ") == 0; }, 30s));

  send_key(d, w, "q");
  int status = -1;
  const bool ended = wait_for([&] { return waitpid(pid, &status, WNOHANG) == pid; }, 30s);
  if (!ended) kill(pid, SIGKILL);
  ASSERT_TRUE(ended) << text_of(out);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text_of(out);
  XCloseDisplay(d);
}

}  // namespace
}  // namespace raystep
