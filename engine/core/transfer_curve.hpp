#pragma once
// How the numbers in an image file relate to light (docs/images.md).
//
// The tracer computes linear light: 0.5 is half the light of 1.0, and Whitted's sums (SPEC 4)
// only make sense on such values. A screen does not show them that way: it shows a code value
// v as light of about v^2.2, so light written as it is looks too dark (0.5 shows as 22 % of
// white). Files of 8 or 16 bits therefore hold *encoded* values: the sRGB curve (IEC 61966-2-1)
// is applied before the light is rounded to codes, and the screen's response undoes it. The
// curve also spends the 256 codes of a byte where the eye sees differences, in the darks.
// Floating-point files (OpenEXR, HDR, PFM) need neither and hold the light itself.
namespace raystep {

// What a file of integer codes holds: sRGB-encoded light (every viewer's default), or the
// light itself, as the original program wrote it to the screen.
enum class Transfer { srgb, linear };

// Light in [0,1] → the sRGB code value in [0,1]: a short straight line near black (so the
// curve's slope stays finite), then a power of 1/2.4. Values outside [0,1] are clamped.
double srgb_encode(double light);

// The inverse: an sRGB code value in [0,1] → light in [0,1].
double srgb_decode(double code);

}  // namespace raystep
