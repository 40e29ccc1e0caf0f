#pragma once
// Which medium a ray travels through (lesson 4). A ray starts in the surrounding space
// (index 1, no attenuation). Hitting an object's surface from the front (against its outward
// normal) enters the object: it is pushed. Hitting from the back leaves it: it is removed,
// wherever it stands in the stack. So nested objects (an air bubble in glass in water) get the
// right pair of indices on every boundary. Touching objects, modelled with two coincident
// surfaces, are one interface: the ray crosses both faces at once, leaving one object and
// entering the other in a single step (render/interface.hpp).
#include <array>
#include <cstdint>

namespace raystep {

class MediumStack {
 public:
  static constexpr int kCapacity = 8;  // deeper nesting is ignored (the extra entries dropped)

  bool empty() const { return size_ == 0; }
  uint32_t top() const { return items_[size_ - 1]; }  // the object the ray is inside
  bool contains(uint32_t object) const {
    for (int i = 0; i < size_; ++i)
      if (items_[i] == object) return true;
    return false;
  }

  MediumStack entering(uint32_t object) const {
    MediumStack s = *this;
    if (s.size_ < kCapacity) s.items_[s.size_++] = object;
    return s;
  }
  MediumStack leaving(uint32_t object) const {
    MediumStack s = *this;
    for (int i = s.size_ - 1; i >= 0; --i) {  // the innermost occurrence
      if (s.items_[i] != object) continue;
      for (int k = i; k + 1 < s.size_; ++k) s.items_[k] = s.items_[k + 1];
      --s.size_;
      break;
    }
    return s;
  }

 private:
  std::array<uint32_t, kCapacity> items_{};
  int size_ = 0;
};

}  // namespace raystep
