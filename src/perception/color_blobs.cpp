#include "rampart/perception/color_blobs.hpp"

#include <algorithm>
#include <cmath>

namespace rampart::perception {

ColorClass PinkClass() {
  ColorClass c;
  c.name = "pink";
  c.y_min = 50;
  c.y_max = 255;
  c.u_min = 120;
  c.u_max = 175;
  c.v_min = 155;
  c.v_max = 255;
  return c;
}

ColorClass GreenClass() {
  ColorClass c;
  c.name = "green";
  c.y_min = 30;
  c.y_max = 255;
  c.u_min = 40;
  c.u_max = 118;
  c.v_min = 0;
  c.v_max = 108;
  return c;
}

std::optional<ColorClass> ColorClassNamed(const std::string& name) {
  if (name == "pink") return PinkClass();
  if (name == "green") return GreenClass();
  return std::nullopt;
}

std::vector<std::string> KnownColorNames() { return {"pink", "green"}; }

namespace {

struct Labelled {
  std::vector<Blob> blobs;
  std::vector<std::vector<int>> pixels;  // linear pixel indices of each blob
};

Labelled Label(const planner::ColorImage& image, const std::vector<ColorClass>& classes,
               int min_area_px, bool keep_pixels) {
  const int W = image.width, H = image.height;
  const std::size_t n = static_cast<std::size_t>(W) * H;
  // classify (the class index + 1, 0 for none)
  std::vector<std::uint8_t> cls(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = image.rgb[3 * i], g = image.rgb[3 * i + 1], b = image.rgb[3 * i + 2];
    const double y = 0.299 * r + 0.587 * g + 0.114 * b;
    const double u = -0.169 * r - 0.331 * g + 0.5 * b + 128.0;
    const double v = 0.5 * r - 0.419 * g - 0.081 * b + 128.0;
    for (std::size_t k = 0; k < classes.size() && k < 255; ++k) {
      const ColorClass& c = classes[k];
      if (y >= c.y_min && y <= c.y_max && u >= c.u_min && u <= c.u_max && v >= c.v_min &&
          v <= c.v_max) {
        cls[i] = static_cast<std::uint8_t>(k + 1);
        break;
      }
    }
  }
  // 4-connected components by flood fill
  Labelled out;
  std::vector<std::uint8_t> seen(n, 0);
  std::vector<int> stack, members;
  for (std::size_t start = 0; start < n; ++start) {
    if (!cls[start] || seen[start]) continue;
    const std::uint8_t k = cls[start];
    stack.assign(1, static_cast<int>(start));
    seen[start] = 1;
    members.clear();
    Blob blob;
    blob.color = classes[k - 1].name;
    blob.u_min = W;
    blob.v_min = H;
    blob.u_max = blob.v_max = -1;
    double su = 0, sv = 0;
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      members.push_back(p);
      const int u = p % W, v = p / W;
      su += u;
      sv += v;
      blob.u_min = std::min(blob.u_min, u);
      blob.u_max = std::max(blob.u_max, u);
      blob.v_min = std::min(blob.v_min, v);
      blob.v_max = std::max(blob.v_max, v);
      const int nb[4] = {u > 0 ? p - 1 : -1, u + 1 < W ? p + 1 : -1, v > 0 ? p - W : -1,
                         v + 1 < H ? p + W : -1};
      for (const int q : nb) {
        if (q >= 0 && !seen[q] && cls[q] == k) {
          seen[q] = 1;
          stack.push_back(q);
        }
      }
    }
    blob.area_px = static_cast<int>(members.size());
    if (blob.area_px < min_area_px) continue;
    blob.centroid_px = {su / blob.area_px, sv / blob.area_px};
    out.blobs.push_back(blob);
    if (keep_pixels) out.pixels.push_back(members);
  }
  return out;
}

}  // namespace

std::vector<Blob> DetectBlobs(const planner::ColorImage& image,
                              const std::vector<ColorClass>& classes, int min_area_px) {
  std::vector<Blob> blobs = Label(image, classes, min_area_px, false).blobs;
  std::stable_sort(blobs.begin(), blobs.end(),
                   [](const Blob& a, const Blob& b) { return a.area_px > b.area_px; });
  return blobs;
}

std::vector<Blob> DetectBlobs(const planner::RgbdFrame& frame,
                              const std::vector<ColorClass>& classes, int min_area_px) {
  Labelled l = Label(frame.color, classes, min_area_px, true);
  const int W = frame.color.width;
  const bool has_depth = frame.depth.width == W && frame.depth.height == frame.color.height;
  std::vector<float> depths;
  for (std::size_t b = 0; b < l.blobs.size() && has_depth; ++b) {
    depths.clear();
    for (const int p : l.pixels[b]) {
      const float d = frame.depth.depth_m[p];
      if (std::isfinite(d)) depths.push_back(d);
    }
    if (depths.empty()) continue;
    std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
    const double d = depths[depths.size() / 2];
    const Eigen::Vector2d& c = l.blobs[b].centroid_px;
    l.blobs[b].position_world = frame.world_from_camera * (d * frame.intrinsics.Ray(c.x(), c.y()));
  }
  std::stable_sort(l.blobs.begin(), l.blobs.end(),
                   [](const Blob& a, const Blob& b) { return a.area_px > b.area_px; });
  return l.blobs;
}

}  // namespace rampart::perception
