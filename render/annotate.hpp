// Text and the colour bar on a rendered image, with OpenCV's built-in Hershey vector fonts (no
// font file needed: the strokes are compiled into libopencv_imgproc).
#pragma once

#include "render/color_scale.hpp"
#include "render/fields.hpp"

#include <opencv2/core.hpp>
#include <string>

namespace blunt {

// Where the parts of a strain-map figure of width x height go: a title band on top, the 3-D
// view below it, the colour bar in a panel on the right. `bar` is the coloured rectangle
// itself: its bottom row shows the scale's min, its top row the max.
struct FigureLayout {
  cv::Rect title, view, panel, bar;
};
FigureLayout figure_layout(int width, int height);

// The colour of bar row `row` (0 = top of the image): colormap(f) with f = (bottom - row) /
// (bar height - 1), where bottom is the bar's last row.
double colorbar_fraction(const cv::Rect& bar, int row);

// Fills `layout.bar` row by row, ticks with values in the field's display unit, the unit above
// the bar and the threshold as a black line across it with its value, on white.
void draw_colorbar(cv::Mat& image, const FigureLayout& layout, const ColorScale& scale,
                   const FieldInfo& field);

// Black text whose capitals are about `height` pixels tall, shrunk to fit `max_width` (0: no
// limit), baseline-left at `origin`.
void put_text(cv::Mat& image, const std::string& text, cv::Point origin, double height,
              int max_width = 0, cv::Scalar colour = cv::Scalar(0, 0, 0));

// The size put_text gives `text` at capitals `height` (no width limit); `baseline` below it.
cv::Size text_size(const std::string& text, double height, int* baseline = nullptr);

// A value in the field's display unit, 3 significant digits ("0.412", "48.2 kPa").
std::string format_value(double si_value, const FieldInfo& field, bool with_unit);

} // namespace blunt
