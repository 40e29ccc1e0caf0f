// Dispersion in the tracer (Tracer::trace; optics/dispersion.hpp; lesson 4, going further):
// white light entering or leaving a dispersive object splits into kWavelengthCount rays, each
// refracted with its own indices and weighted by its share of each channel. Checked on
// scenes/prism.json: no dispersion is today's picture bit for bit, every wavelength obeys
// Snell's law with its own index, the split adds up to the undispersed colour where every
// wavelength sees the same grey, and on the checker the prism throws colour fringes.
#include <gtest/gtest.h>

#include <cmath>

#include "render/renderer.hpp"
#include "render/tracer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/paths.hpp"
#include "support/trace_sample.hpp"
#include "trace/ray_tree.hpp"

namespace raystep {
namespace {

SceneDescription prism_description(int width, int height) {
  SceneDescription d = load_scene_description(test::source_path("scenes/prism.json"));
  d.camera.width = width;
  d.camera.height = height;
  return d;
}

ObjectDescription& prism_of(SceneDescription& d) {
  for (auto& o : d.objects)
    if (o.dispersion) return o;
  throw std::runtime_error("scenes/prism.json has no dispersive object");
}

Image render(const SceneDescription& d, Stage stage = Stage::shadows) {
  const Scene scene = build_scene(d);
  RenderOptions o;
  o.stage = stage;
  o.threads = 2;
  const auto accel = make_accelerator(scene, o);
  const TextureSampler textures(scene, o.texture_filter);
  return render_image(scene, *accel, o, textures);
}

TEST(dispersion_render, no_dispersion_is_the_picture_without_it_bit_for_bit) {
  SceneDescription without = prism_description(80, 60);
  prism_of(without).dispersion.reset();
  SceneDescription zero = prism_description(80, 60);
  prism_of(zero).dispersion = DispersionDescription{DispersionDescription::Kind::cauchy_b, 0.0};
  const Image a = render(without), b = render(zero);
  EXPECT_TRUE(a.data() == b.data());
  // And the dispersive prism does change it: the test can fail.
  EXPECT_FALSE(render(prism_description(80, 60)).data() == a.data());
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0));
}

TEST(dispersion_render, every_wavelength_obeys_snells_law_with_its_own_index) {
  const Scene scene = build_scene(prism_description(400, 300));
  RenderOptions o;
  o.accel = AccelKind::bvh;
  const RayTree tree = test::trace_sample(scene, o, 200.5, 150.5);
  const RayNode& root = tree.root();
  ASSERT_TRUE(root.surface);
  const Object& prism = scene.objects[root.surface->object];
  ASSERT_TRUE(prism.dispersion.dispersive()) << "pixel 200,150 should see the prism";

  std::vector<const RayNode*> split;
  int checked = 0;
  for (const RayNode& n : tree.rays) {
    if (n.start.kind != RayKind::refracted || n.start.parent < 0) continue;
    const RayNode& parent = tree.rays[n.start.parent];
    ASSERT_TRUE(parent.surface);
    const double lambda = n.start.wavelength;
    EXPECT_GT(lambda, 0.0) << "every ray refracted by the prism carries a wavelength";
    // The indices on either side at this ray's wavelength.
    double n1 = parent.surface->index_incident, n2 = parent.surface->index_beyond;
    if (parent.start.wavelength == 0.0) {  // the split: white light entering the prism
      split.push_back(&n);
      EXPECT_EQ(n1, 1.0);
      n2 = prism.index_at(lambda);
    } else {
      EXPECT_EQ(parent.start.wavelength, lambda);  // a wavelength stays with its rays
    }
    const Vec3 normal = parent.surface->shading_normal;  // flat faces: the face normal
    const double sin1 = std::sin(angle_between(parent.start.ray.direction, -normal));
    const double sin2 = std::sin(angle_between(n.start.ray.direction, -normal));
    EXPECT_NEAR(n1 * sin1, n2 * sin2, 1e-9) << "at " << lambda << " nm";
    ++checked;
  }
  ASSERT_EQ(split.size(), static_cast<size_t>(kWavelengthCount));
  EXPECT_GT(checked, kWavelengthCount);  // the exits too
  // Blue bends more than red: the deviation from the white ray grows as the wavelength falls.
  for (size_t k = 1; k < split.size(); ++k) {
    EXPECT_LT(split[k - 1]->start.wavelength, split[k]->start.wavelength);
    EXPECT_GT(angle_between(split[k - 1]->start.ray.direction, root.start.ray.direction),
              angle_between(split[k]->start.ray.direction, root.start.ray.direction));
  }
}

TEST(dispersion_render, the_split_adds_up_to_the_undispersed_colour_on_a_grey_background) {
  // One square of the prism's flint facing the camera, before a grey background: a refracted
  // ray enters it and never meets another surface, so each wavelength brings back the same
  // grey, and the weighted sum is Kt times that grey, as for the undispersed ray, to rounding.
  auto sheet = [](bool dispersive) {
    SceneDescription d = prism_description(40, 30);
    ObjectDescription o = prism_of(d);
    InlineMesh m;
    m.vertices = {{-3, -2, 0}, {3, -2, 0}, {3, 4, 0}, {-3, 4, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    o.geometry = m;
    o.transform.clear();
    if (!dispersive) o.dispersion.reset();
    d.objects = {o};
    d.background = Color(0.5);
    d.ambient = Color(0.0);
    return render(d, Stage::refraction);
  };
  const Image a = sheet(true), b = sheet(false);
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(a.at(x, y)[k], b.at(x, y)[k], 1e-12) << x << "," << y;
  EXPECT_GT(a.at(20, 15).r, 0.4);  // the sheet lets most of the grey through
}

TEST(dispersion_render, through_a_prism_on_grey_the_split_differs_only_where_paths_part) {
  // Through the whole prism the wavelengths leave by their own paths: each has its own Fresnel
  // split at the exit face, and near the critical angle some are reflected whole where others
  // pass. On a grey background that moves a pixel by a few parts in a thousand on average, and
  // by more only on the few pixels where the wavelengths' paths part.
  auto grey = [](bool dispersive) {
    SceneDescription d = prism_description(80, 60);
    const ObjectDescription prism = prism_of(d);
    d.objects = {prism};
    if (!dispersive) d.objects[0].dispersion.reset();
    d.background = Color(0.5);
    d.ambient = Color(0.0);
    return render(d, Stage::refraction);
  };
  const Image a = grey(true), b = grey(false);
  double sum = 0.0;
  int over = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const Color d = glm::abs(a.at(x, y) - b.at(x, y));
      const double m = std::max({d.r, d.g, d.b});
      sum += m;
      over += m > 5e-3;
    }
  const int pixels = a.width() * a.height();
  EXPECT_LT(sum / pixels, 2e-3);
  EXPECT_LT(over, pixels / 10);
}

TEST(dispersion_render, a_prism_on_a_checker_throws_a_spectrum) {
  // The checker, the floor and the light are all grey: without dispersion no pixel has a hue;
  // with it the checker's edges seen through the prism are fringed red on one side and blue on
  // the other.
  auto hues = [](const Image& image, int* reds, int* blues) {
    *reds = *blues = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const Color c = image.at(x, y);
        if (c.r > c.b + 0.05 && c.r > c.g + 0.02) ++*reds;
        if (c.b > c.r + 0.05) ++*blues;
      }
  };
  SceneDescription plain = prism_description(200, 150);
  prism_of(plain).dispersion.reset();
  int reds = 0, blues = 0;
  hues(render(plain), &reds, &blues);
  EXPECT_EQ(reds + blues, 0);
  hues(render(prism_description(200, 150)), &reds, &blues);
  EXPECT_GT(reds, 20);
  EXPECT_GT(blues, 20);
}

}  // namespace
}  // namespace raystep
