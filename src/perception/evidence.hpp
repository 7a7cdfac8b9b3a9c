#pragma once
// Internal: what a frame shows, as points in the corrected table frame and as a metric
// top-down grid on the table plane (docs/perception.md, "Method").

#include <cstddef>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "mog/geom/vec2.hpp"

namespace mog::perception::detail {

/// What a pixel's point is.
enum class PixelClass : std::uint8_t {
  none,     ///< no reading and no colour evidence, or off the table (below it)
  table,    ///< on the plane
  object,   ///< standing above the plane
  between,  ///< above the plane's band but below an object's minimum height
};

/// Per pixel of the frame (row-major): the point in the corrected table frame (m).
struct FramePoints {
  int width = 0;
  int height = 0;
  std::vector<double> x, y, h;
  std::vector<PixelClass> cls;
  std::vector<std::int8_t> color;     ///< colour class of object pixels, -1 unknown
  std::vector<std::uint8_t> filled;   ///< 1: no depth reading, the point placed from colour
  /// 1: an object pixel much darker than the object pixels around it: a wall in shade or
  /// a gap between touching neighbours (their tops are lit alike)
  std::vector<std::uint8_t> dark;
  std::size_t objects = 0;            ///< object pixels
};

/// Cell labels of the grid.
enum CellLabel : std::uint8_t { kUnknown = 0, kTable = 1, kObject = 2 };

/// A metric grid on the table plane: cell (col, row) has its centre at
/// (x0 + (col + 0.5) cell, y0 + (row + 0.5) cell) in the table frame.
struct Grid {
  double x0 = 0.0;
  double y0 = 0.0;
  double cell = 0.001;
  int cols = 0;
  int rows = 0;
  cv::Mat label;   ///< CV_8U CellLabel
  cv::Mat height;  ///< CV_32F mean height of the cell's object points (m)
  cv::Mat color;   ///< CV_8S colour class, -1 none
  cv::Mat blob;    ///< CV_32S blob index + 1, 0 none
  cv::Mat edge;    ///< CV_8U 1: an object cell holding a dark pixel (an edge, not a top)

  [[nodiscard]] geom::Vec2 centre(int col, int row) const {
    return {x0 + (col + 0.5) * cell, y0 + (row + 0.5) * cell};
  }
  /// The cell holding (x, y); false outside the grid.
  [[nodiscard]] bool cell_of(double x, double y, int& col, int& row) const {
    col = static_cast<int>(std::floor((x - x0) / cell));
    row = static_cast<int>(std::floor((y - y0) / cell));
    return col >= 0 && row >= 0 && col < cols && row < rows;
  }
};

/// A connected region of object cells of one colour.
struct Blob {
  int color = -1;
  cv::Rect box;             ///< cells
  std::size_t cells = 0;
  double top_height_m = 0.0;  ///< median cell height
};

}  // namespace mog::perception::detail
