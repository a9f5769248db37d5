#include "obscal/io/image_decoding.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "obscal/io/input_error.h"
#include "obscal/io/printable_text.h"

namespace obscal::io {
namespace {

struct RawEncoding {
  const char* name;
  int type;            // of the pixels as stored
  int to_gray;         // cv::cvtColor code, or -1 for gray
};

constexpr RawEncoding kRawEncodings[] = {
    {"mono8", CV_8UC1, -1},  {"8UC1", CV_8UC1, -1},  {"mono16", CV_16UC1, -1},
    {"16UC1", CV_16UC1, -1}, {"bgr8", CV_8UC3, cv::COLOR_BGR2GRAY},  {"rgb8", CV_8UC3, cv::COLOR_RGB2GRAY},
    {"bgra8", CV_8UC4, cv::COLOR_BGRA2GRAY}, {"rgba8", CV_8UC4, cv::COLOR_RGBA2GRAY},
};

bool hostIsBigEndian() {
  const std::uint16_t one = 1;
  return *reinterpret_cast<const std::uint8_t*>(&one) == 0;
}

std::string encodingList() {
  std::string list;
  for (const RawEncoding& e : kRawEncodings) list += (list.empty() ? "" : ", ") + std::string(e.name);
  return list;
}

}  // namespace

const std::vector<std::string>& supportedRawImageEncodings() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const RawEncoding& e : kRawEncodings) out.emplace_back(e.name);
    return out;
  }();
  return names;
}

cv::Mat grayFromRawImage(const RawImageView& raw, const std::string& source) {
  const RawEncoding* encoding = nullptr;
  for (const RawEncoding& e : kRawEncodings) {
    if (raw.encoding == e.name) encoding = &e;
  }
  if (encoding == nullptr) {
    throw InputError(source, 0, "image encoding " + quotedField(raw.encoding) + " is not supported (supported: " +
                                    encodingList() + ")");
  }
  if (raw.width == 0 || raw.height == 0) throw InputError(source, 0, "the image is empty (width or height 0)");
  const std::uint64_t row_bytes = std::uint64_t{raw.width} * CV_ELEM_SIZE(encoding->type);
  if (raw.step < row_bytes) {
    throw InputError(source, 0, "the row step " + std::to_string(raw.step) + " is shorter than a row of " +
                                    std::to_string(raw.width) + " " + raw.encoding + " pixels");
  }
  const std::uint64_t expected = std::uint64_t{raw.step} * raw.height;
  if (raw.size != expected || raw.width > static_cast<std::uint32_t>(INT32_MAX) ||
      raw.height > static_cast<std::uint32_t>(INT32_MAX)) {
    throw InputError(source, 0, "the image data has " + std::to_string(raw.size) + " bytes, expected step x height = " +
                                    std::to_string(expected));
  }
  // A view of the message's bytes (not written through), copied below by every conversion.
  const cv::Mat stored(static_cast<int>(raw.height), static_cast<int>(raw.width), encoding->type,
                       const_cast<std::uint8_t*>(raw.data), raw.step);
  cv::Mat gray;
  if (encoding->type == CV_16UC1) {
    cv::Mat native = stored.clone();
    if (raw.big_endian != hostIsBigEndian()) {
      for (int r = 0; r < native.rows; ++r) {
        auto* row = native.ptr<std::uint16_t>(r);
        for (int c = 0; c < native.cols; ++c) row[c] = static_cast<std::uint16_t>((row[c] >> 8) | (row[c] << 8));
      }
    }
    // The high byte: value / 256, rounded down (convertTo would round to nearest).
    gray.create(native.rows, native.cols, CV_8UC1);
    for (int r = 0; r < native.rows; ++r) {
      const auto* in = native.ptr<std::uint16_t>(r);
      auto* out = gray.ptr<std::uint8_t>(r);
      for (int c = 0; c < native.cols; ++c) out[c] = static_cast<std::uint8_t>(in[c] >> 8);
    }
  } else if (encoding->to_gray < 0) {
    gray = stored.clone();
  } else {
    cv::cvtColor(stored, gray, encoding->to_gray);
  }
  return gray;
}

cv::Mat grayFromEncodedImage(const std::uint8_t* data, std::size_t size, const std::string& source) {
  if (size == 0) throw InputError(source, 0, "the compressed image is empty");
  if (size > static_cast<std::size_t>(INT32_MAX)) throw InputError(source, 0, "the compressed image is larger than 2 GiB");
  cv::Mat gray;
  try {
    const cv::Mat bytes(1, static_cast<int>(size), CV_8UC1, const_cast<std::uint8_t*>(data));
    gray = cv::imdecode(bytes, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& e) {
    throw InputError(source, 0, std::string("the compressed image cannot be decoded: ") + printableText(e.what()));
  }
  if (gray.empty()) {
    throw InputError(source, 0, "the compressed image cannot be decoded (not an image, truncated, or a format "
                                "OpenCV cannot read)");
  }
  if (gray.type() != CV_8UC1) throw InputError(source, 0, "the compressed image did not decode to 8-bit gray");
  return gray;
}

}  // namespace obscal::io
