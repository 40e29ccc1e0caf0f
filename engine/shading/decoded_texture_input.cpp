#include "shading/decoded_texture_input.hpp"

#include <cstring>
#include <map>
#include <mutex>

namespace raystep {

namespace {

// The images lent, by name. The texture system may open an image again at any time (it closes
// files when it holds too many), from any thread, so the registry is shared and locked.
std::mutex registry_mutex;
std::map<std::string, const Image*>& registry() {
  static std::map<std::string, const Image*> images;
  return images;
}

const Image* lent_image(const std::string& name) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  const auto found = registry().find(name);
  return found == registry().end() ? nullptr : found->second;
}

class DecodedTextureInput final : public OIIO::ImageInput {
 public:
  const char* format_name() const override { return "raystep-decoded"; }

  bool open(const std::string& name, OIIO::ImageSpec& spec) override {
    image_ = lent_image(name);
    if (image_ == nullptr) {
      errorfmt("no decoded texture is lent under the name {}", name);
      return false;
    }
    m_spec = OIIO::ImageSpec(image_->width(), image_->height(), 3, OIIO::TypeDesc::FLOAT);
    m_spec.attribute("oiio:ColorSpace", "linear");
    spec = m_spec;
    return true;
  }

  bool close() override {
    image_ = nullptr;
    return true;
  }

  // One row of RGB floats, row 0 at the top, as Image stores them.
  bool read_native_scanline(int subimage, int miplevel, int y, int, void* data) override {
    if (image_ == nullptr || subimage != 0 || miplevel != 0 || y < 0 || y >= image_->height())
      return false;
    const size_t row = static_cast<size_t>(image_->width()) * 3;
    std::memcpy(data, image_->data().data() + static_cast<size_t>(y) * row, row * sizeof(float));
    return true;
  }

 private:
  const Image* image_ = nullptr;
};

}  // namespace

void lend_decoded_texture(const std::string& name, const Image& image) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  registry()[name] = &image;
}

void withdraw_decoded_texture(const std::string& name) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  registry().erase(name);
}

OIIO::ImageInput* make_decoded_texture_input() { return new DecodedTextureInput; }

}  // namespace raystep
