#pragma once
// The fast way to read one pixel of a ray-tree file: the parser's events (nlohmann's SAX
// interface, here in plain types) fill the model directly, with no parsed value in between.
//
// It never explains a mistake. Whatever it is not sure of -- a wrong type, a value out of
// range, a member it does not know, one missing or given twice -- it throws NotSure, and the
// file is read again by the careful reader (tree_reader.cpp), which builds each pixel's values
// and says exactly what is wrong where. So the two readers accept the same files and every
// message comes from one place; a good file is read once, fast.
#include <cstdint>
#include <string>
#include <vector>

#include "trace/tree_file.hpp"

namespace raystep {

struct FillerMembers;  // the member names of each object (tree_pixel_filler.cpp)

// Thrown by PixelFiller at anything it cannot vouch for.
struct NotSure {};

class PixelFiller {
 public:
  // The image's size, to check the pixel's [x, y].
  PixelFiller(int width, int height) : width_(width), height_(height) {}

  // The events of one element of "pixels", its own start_object first; finished() says
  // when that object has closed.
  void null();
  void boolean(bool b);
  void integer(int64_t x);
  void unsigned_integer(uint64_t x);
  void floating(double x);
  void string(const std::string& s);
  void key(const std::string& k);
  void start_object();
  void start_array();
  void end_object();
  void end_array();

  bool finished() const { return done_; }
  // The pixel read (its `where` is left to the caller); valid once finished().
  PixelTree take() { return std::move(pixel_); }

 private:
  // The objects and arrays of the schema, each read in its own way.
  enum class Ctx {
    pixel,
    sample,
    ray,
    surface,
    media,
    secondary,
    light,
    traversal,
    terms,
    crossed_face,
    pixel_xy,
    numbers,
    samples,
    rays,
    frame,
    frame_row,
    vertices,
    texel,
    crossed,
    lights,
    blockers,
    absorption,
    tested,
    tested_pair,
    children
  };
  struct Open {
    Ctx ctx;
    size_t count = 0;           // elements of an array so far
    uint32_t seen = 0;          // members of an object so far, one bit per known name
    double* numbers = nullptr;  // Ctx::numbers: where the fixed-length array goes
    size_t length = 0;          // Ctx::numbers: how many it must hold
    bool nulls = true;          // Ctx::numbers: null allowed (non-finite as the writer wrote it)
  };

  // A scalar of the document, whatever the event that brought it.
  struct Scalar {
    enum Type { null, boolean, integer, unsigned_integer, floating, string } type;
    int64_t i = 0;
    uint64_t u = 0;
    double d = 0;
    bool b = false;
    const std::string* s = nullptr;
  };
  void scalar(const Scalar& v);
  void start(bool array);
  void end(bool array);
  void member_scalar(Open& o, const Scalar& v);
  void member_container(Open& o, bool array);
  void element_scalar(Open& o, const Scalar& v);
  void element_container(Ctx parent, size_t index, bool array);
  void close(const Open& o);
  static const FillerMembers* members_of(Ctx ctx);  // null for an array

  // The model's parts being filled: the last of each list.
  Sample& sample();
  RayNode& ray();
  SurfaceRecord& surface();
  LightRecord& light_term();

  void push(Ctx ctx) { stack_.push_back({ctx}); }
  void push_numbers(double* where, size_t length, bool nulls);
  void push_vec3(Vec3& v);

  int width_, height_;
  bool done_ = false;
  PixelTree pixel_;
  std::vector<Open> stack_;
  int member_ = -1;  // the index of the member just named, in its object's list of names
  // Values kept until their object closes: the model holds them in another shape.
  Vec2 barycentric_{0.0};
  int texel_[2] = {0, 0};
  uint32_t pair_id_ = 0;  // the sphere id of the [id, hit] pair being read
};

}  // namespace raystep
