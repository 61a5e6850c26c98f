#include "render/annotate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace blunt {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

} // namespace

FigureLayout figure_layout(int width, int height) {
  FigureLayout l;
  const int title_h = std::clamp(int(std::lround(height * 0.07)), 1, 160);
  const int panel_w = std::clamp(int(std::lround(width * 0.13)), 1, 480);
  l.title = cv::Rect(0, 0, width, std::min(title_h, height));
  l.view = cv::Rect(0, l.title.height, std::max(1, width - panel_w),
                    std::max(1, height - l.title.height));
  l.panel = cv::Rect(l.view.width, l.title.height, width - l.view.width, l.view.height);
  const int bar_x = l.panel.x + std::max(1, int(std::lround(l.panel.width * 0.12)));
  const int bar_w = std::max(1, int(std::lround(l.panel.width * 0.2)));
  const int bar_y = l.panel.y + std::max(1, int(std::lround(l.panel.height * 0.1)));
  const int bar_h = std::max(2, int(std::lround(l.panel.height * 0.8)));
  l.bar = cv::Rect(bar_x, bar_y, bar_w, bar_h);
  return l;
}

double colorbar_fraction(const cv::Rect& bar, int row) {
  return double(bar.y + bar.height - 1 - row) / (bar.height - 1);
}

void put_text(cv::Mat& image, const std::string& text, cv::Point origin, double height,
              int max_width, cv::Scalar colour) {
  int baseline = 0;
  const cv::Size unit = cv::getTextSize(text, kFont, 1.0, 1, &baseline);
  double scale = height / std::max(1, unit.height);
  if (max_width > 0 && unit.width * scale > max_width) scale = double(max_width) / unit.width;
  const int thickness = std::max(1, int(std::lround(scale * 1.6)));
  cv::putText(image, text, origin, kFont, scale, colour, thickness, cv::LINE_AA);
}

cv::Size text_size(const std::string& text, double height, int* baseline) {
  int below = 0;
  const cv::Size unit = cv::getTextSize(text, kFont, 1.0, 1, &below);
  const double scale = height / std::max(1, unit.height);
  if (baseline) *baseline = int(std::ceil(below * scale));
  return {int(std::ceil(unit.width * scale)), int(std::ceil(unit.height * scale))};
}

std::string format_value(double si_value, const FieldInfo& field, bool with_unit) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3g", si_value * field.factor);
  std::string s = buf;
  if (with_unit && field.unit != "-") s += " " + field.unit;
  return s;
}

void draw_colorbar(cv::Mat& image, const FigureLayout& l, const ColorScale& scale,
                   const FieldInfo& field) {
  cv::rectangle(image, l.panel, cv::Scalar(255, 255, 255), cv::FILLED);
  const cv::Rect& bar = l.bar;
  for (int row = bar.y; row < bar.y + bar.height; ++row) {
    const double f = colorbar_fraction(bar, row);
    const Rgb c = colormap(scale.kind, f);
    cv::line(image, {bar.x, row}, {bar.x + bar.width - 1, row}, cv::Scalar(c.b, c.g, c.r));
  }
  const double text_h = std::clamp(bar.height * 0.025, 6.0, 40.0);
  const int tick = std::max(3, bar.width / 4);
  const int label_w = l.panel.x + l.panel.width - (bar.x + bar.width + tick + 4) - 2;
  std::optional<double> threshold_f;
  if (scale.threshold) threshold_f = scale.fraction(*scale.threshold);
  for (int i = 0; i <= 4; ++i) {
    const double f = i / 4.0;
    if (threshold_f && std::abs(f - *threshold_f) < 0.06 && *threshold_f >= 0 && *threshold_f <= 1)
      continue; // the threshold's label takes this place
    const int row = bar.y + bar.height - 1 - int(std::lround(f * (bar.height - 1)));
    cv::line(image, {bar.x + bar.width, row}, {bar.x + bar.width + tick, row}, cv::Scalar(0, 0, 0));
    put_text(image, format_value(scale.min + f * (scale.max - scale.min), field, false),
             {bar.x + bar.width + tick + 4, row + int(text_h / 2)}, text_h, label_w);
  }
  if (threshold_f && *threshold_f >= 0 && *threshold_f <= 1) {
    const int row = bar.y + bar.height - 1 - int(std::lround(*threshold_f * (bar.height - 1)));
    const int thick = std::max(1, bar.height / 200);
    cv::line(image, {bar.x - tick, row}, {bar.x + bar.width + tick, row}, cv::Scalar(0, 0, 0),
             thick);
    put_text(image, format_value(*scale.threshold, field, false) + " thr.",
             {bar.x + bar.width + tick + 4, row + int(text_h / 2)}, text_h, label_w,
             cv::Scalar(0, 0, 200));
  }
  const std::string unit = field.unit == "-" ? field.label : field.label + " (" + field.unit + ")";
  put_text(image, unit, {l.panel.x + 2, bar.y - int(text_h)}, text_h, l.panel.width - 4);
}

} // namespace blunt
