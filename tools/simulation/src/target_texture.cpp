#include "obscal/simulation/target_texture.h"

#include <cmath>
#include <memory>
#include <string>

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include "obscal/core/errors.h"

namespace obscal {
namespace simulation {
namespace {

// Kalibr's tags: 6 x 6 data bits inside a black border two bits wide.
constexpr int kDataBits = 6;
constexpr int kBorderBits = 2;
constexpr int kTagBits = kDataBits + 2 * kBorderBits;
// libapriltag's tag36h11 layout: bit i of a code (most significant first) sits at (bit_x[i], bit_y[i])
// bits from the top-left of its one-bit black border, as apriltag_to_image draws it (row 0 at the top).
constexpr int kLibraryBorderBits = 1;

std::vector<std::array<bool, 36>> tag36h11Bits(int tag_count) {
  const std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)> family(tag36h11_create(), tag36h11_destroy);
  std::vector<std::array<bool, 36>> bits(static_cast<std::size_t>(tag_count));
  for (int k = 0; k < tag_count; ++k) {
    const std::uint64_t code = family->codes[k];
    for (std::uint32_t i = 0; i < family->nbits; ++i) {
      const int col = static_cast<int>(family->bit_x[i]) - kLibraryBorderBits;
      const int row = static_cast<int>(family->bit_y[i]) - kLibraryBorderBits;
      bits[static_cast<std::size_t>(k)][static_cast<std::size_t>(row * kDataBits + col)] =
          ((code >> (family->nbits - 1 - i)) & 1u) != 0;
    }
  }
  return bits;
}

// Position of a coordinate along one axis of an AprilGrid: in tag `index`'s span, or in the gap
// before tag `index` (index = count: the gap after the last tag), or outside the pattern.
struct AxisCell {
  enum Kind { kTag, kGap, kOutside } kind;
  int index;
  double offset;  // from the start of the tag (kTag)
};

AxisCell classify(double value, int count, double tag_size, double gap) {
  const double pitch = tag_size + gap;
  if (value < -gap || value >= count * pitch) return {AxisCell::kOutside, 0, 0.0};
  const int index = static_cast<int>(std::floor(value / pitch));
  const double offset = value - index * pitch;
  if (index >= 0 && index < count && offset < tag_size) return {AxisCell::kTag, index, offset};
  return {AxisCell::kGap, index + 1, 0.0};
}

}  // namespace

TargetTexture::TargetTexture(const CalibrationTarget& target, std::optional<double> paper_margin_m)
    : target_(target) {
  if (paper_margin_m && !(std::isfinite(*paper_margin_m) && *paper_margin_m >= 0.0)) {
    throw InvalidArgument("TargetTexture: paper margin " + std::to_string(*paper_margin_m) +
                          " m must be finite and not negative");
  }
  if (target.kind() == TargetKind::kAprilGrid) {
    const AprilGridParameters& p = target.aprilGridParameters();
    if (target.tagCount() > kTag36h11Codes) {
      throw InvalidArgument("TargetTexture: an AprilGrid of tagCols x tagRows = " + std::to_string(target.tagCount()) +
                            " tags needs more than the " + std::to_string(kTag36h11Codes) + " codes of tag36h11");
    }
    tag_bits_ = tag36h11Bits(target.tagCount());
    const double gap = p.tag_spacing * p.tag_size_m;
    const double margin = paper_margin_m.value_or(p.tag_size_m);
    min_x_ = min_y_ = -gap - margin;
    max_x_ = p.tag_cols * (p.tag_size_m + gap) + margin;
    max_y_ = p.tag_rows * (p.tag_size_m + gap) + margin;
  } else {
    const CheckerboardParameters& p = target.checkerboardParameters();
    const double margin_x = paper_margin_m.value_or(p.col_spacing_m);
    const double margin_y = paper_margin_m.value_or(p.row_spacing_m);
    min_x_ = -p.col_spacing_m - margin_x;
    min_y_ = -p.row_spacing_m - margin_y;
    max_x_ = p.corner_cols * p.col_spacing_m + margin_x;
    max_y_ = p.corner_rows * p.row_spacing_m + margin_y;
  }
}

float TargetTexture::reflectance(double x, double y) const {
  if (!(x >= min_x_ && x < max_x_ && y >= min_y_ && y < max_y_)) return kOffTarget;
  return target_.kind() == TargetKind::kAprilGrid ? aprilGridReflectance(x, y) : checkerboardReflectance(x, y);
}

float TargetTexture::aprilGridReflectance(double x, double y) const {
  const AprilGridParameters& p = target_.aprilGridParameters();
  const double gap = p.tag_spacing * p.tag_size_m;
  const AxisCell cx = classify(x, p.tag_cols, p.tag_size_m, gap);
  const AxisCell cy = classify(y, p.tag_rows, p.tag_size_m, gap);
  if (cx.kind == AxisCell::kOutside || cy.kind == AxisCell::kOutside) return 1.0f;  // paper margin
  if (cx.kind == AxisCell::kGap && cy.kind == AxisCell::kGap) return 0.0f;         // corner square
  if (cx.kind != AxisCell::kTag || cy.kind != AxisCell::kTag) return 1.0f;         // gap between two tags
  const double bit_size = p.tag_size_m / kTagBits;
  const int bit_x = std::min(kTagBits - 1, static_cast<int>(cx.offset / bit_size));
  const int bit_y = std::min(kTagBits - 1, static_cast<int>(cy.offset / bit_size));  // from the bottom
  if (bit_x < kBorderBits || bit_x >= kTagBits - kBorderBits || bit_y < kBorderBits ||
      bit_y >= kTagBits - kBorderBits) {
    return 0.0f;
  }
  const int col = bit_x - kBorderBits;
  const int row = kTagBits - kBorderBits - 1 - bit_y;  // the code's rows run from the top (largest y) down
  const int tag = cy.index * p.tag_cols + cx.index;
  return tag_bits_[static_cast<std::size_t>(tag)][static_cast<std::size_t>(row * kDataBits + col)] ? 1.0f : 0.0f;
}

float TargetTexture::checkerboardReflectance(double x, double y) const {
  const CheckerboardParameters& p = target_.checkerboardParameters();
  const double i = std::floor(x / p.col_spacing_m) + 1.0;
  const double j = std::floor(y / p.row_spacing_m) + 1.0;
  if (i < 0.0 || i > p.corner_cols || j < 0.0 || j > p.corner_rows) return 1.0f;  // paper margin
  return std::fmod(i + j, 2.0) == 0.0 ? 0.0f : 1.0f;
}

}  // namespace simulation
}  // namespace obscal
