// Not a mistake: the shape of a lesson's student.cpp as shipped, every function a stub. The
// suite loads it to check that stubs are reported as not written and the engine stands in.
#include "mistakes.hpp"

namespace {

using namespace raystep;

SamplePoints stub_image_points(int, int, bool) { student::not_written_yet(); }
Ray stub_primary_ray(const Camera&, double, double) { student::not_written_yet(); }

}  // namespace

RAYSTEP_MISTAKE(all_stubs) {
  p.image_points = stub_image_points;
  p.primary_ray = stub_primary_ray;
}
