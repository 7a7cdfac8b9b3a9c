#include "footprint_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "mog/geom/polygon_ops.hpp"

namespace mog::perception::detail {

namespace {

using geom::Vec2;

// Signed distance of p to a convex counter-clockwise ring: positive inside.
double signed_distance(std::span<const Vec2> ring, Vec2 p) {
  double worst = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 a = ring[i];
    const Vec2 e = ring[(i + 1) % ring.size()] - a;
    const double len = geom::norm(e);
    worst = std::max(worst, (e.y * (p.x - a.x) - e.x * (p.y - a.y)) / len);
  }
  if (worst <= 0.0) return -worst;
  return -geom::distance(ring, p);
}

double soft(double v) { return std::clamp(v, 0.0, 1.0); }

// Evidence maps of one blob for a footprint of height `h`, over fine cells `region`:
// channel 0 for the footprint's core, 1 for its inner band, 2 for its outer ring.
cv::Mat evidence_maps(const Grid& g, const cv::Rect& region, int blob_label, double h, double tol) {
  cv::Mat m(region.height, region.width, CV_32FC3, cv::Scalar::all(0.0));
  for (int r = 0; r < region.height; ++r) {
    const int gr = region.y + r;
    const auto* lab = g.label.ptr<std::uint8_t>(gr);
    const auto* bl = g.blob.ptr<std::int32_t>(gr);
    const auto* hh = g.height.ptr<float>(gr);
    auto* out = m.ptr<cv::Vec3f>(r);
    for (int c = 0; c < region.width; ++c) {
      const int gc = region.x + c;
      cv::Vec3f v(0.0f, 0.0f, 0.0f);
      if (bl[gc] == blob_label) {
        const double ch = hh[gc];
        const bool top = std::abs(ch - h) <= tol;
        const bool tall = ch > h + tol;
        v = {top ? 1.0f : (tall ? -1.0f : -0.5f), tall ? -1.0f : 1.0f, top ? 0.0f : 0.5f};
      } else if (lab[gc] == kObject) {
        v = {-1.0f, -0.5f, 1.0f};
      } else if (lab[gc] == kTable) {
        v = {-1.0f, -1.0f, 1.0f};
      } else {
        v = {0.0f, 0.0f, 0.5f};
      }
      out[c] = v;
    }
  }
  return m;
}

}  // namespace

FootprintTemplates::FootprintTemplates(std::span<const ShapeType> types, double coarse_cell_m, double band_m,
                                       double angle_step_rad, double ring_weight)
    : cell_(coarse_cell_m) {
  for (const ShapeType& t : types) {
    const double period = t.period_rad();
    const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(period / angle_step_rad - 1e-9)));
    const double step = period / static_cast<double>(n);
    const int hs = static_cast<int>(std::ceil((t.radius_m + band_m + cell_) / cell_));
    const int s = 2 * hs + 1;
    std::vector<cv::Mat> mats;
    std::vector<double> angs;
    double area = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double a = static_cast<double>(k) * step;
      const geom::ConvexPolygon p = t.footprint.transformed({0.0, 0.0, a});
      cv::Mat m(s, s, CV_32FC3, cv::Scalar::all(0.0));
      double sum_in = 0.0;
      for (int r = 0; r < s; ++r) {
        auto* row = m.ptr<cv::Vec3f>(r);
        for (int c = 0; c < s; ++c) {
          const Vec2 q{(c - hs) * cell_, (r - hs) * cell_};
          const double sd = signed_distance(p.vertices(), q);
          const double in = soft(0.5 + sd / cell_);
          const double core = soft(0.5 + (sd - band_m) / cell_);
          const double outer = soft(0.5 + (sd + band_m) / cell_);
          row[c] = cv::Vec3f(static_cast<float>(core), static_cast<float>(in - core),
                             static_cast<float>(ring_weight * (outer - in)));
          sum_in += in;
        }
      }
      area = sum_in;
      mats.push_back(m);
      angs.push_back(a);
    }
    templates_.push_back(std::move(mats));
    angles_.push_back(std::move(angs));
    areas_.push_back(area);
  }
}

std::vector<Placement> search_blob(const Grid& g, std::span<const Blob> blobs, std::size_t b,
                                   std::span<const ShapeType> types, std::span<const std::size_t> type_ids,
                                   const FootprintTemplates& templates, double tol) {
  std::vector<Placement> out;
  if (type_ids.empty()) return out;
  const double c2 = templates.coarse_cell();
  const int factor = std::max(1, static_cast<int>(std::lround(c2 / g.cell)));
  double radius = 0.0;
  for (const std::size_t t : type_ids) radius = std::max(radius, types[t].radius_m);
  const int pad = static_cast<int>(std::ceil((radius + 0.006) / g.cell));
  cv::Rect region = blobs[b].box;
  region.x -= pad;
  region.y -= pad;
  region.width += 2 * pad;
  region.height += 2 * pad;
  region.width += (factor - region.width % factor) % factor;
  region.height += (factor - region.height % factor) % factor;
  // the part inside the grid; the rest stays unknown (zeros)
  const cv::Rect inside = region & cv::Rect(0, 0, g.cols, g.rows);
  if (inside.area() == 0) return out;

  std::vector<double> heights;
  for (const std::size_t t : type_ids) {
    bool seen = false;
    for (const double h : heights) seen = seen || std::abs(h - types[t].height_m) < 1e-6;
    if (!seen) heights.push_back(types[t].height_m);
  }
  for (const double h : heights) {
    cv::Mat fine(region.height, region.width, CV_32FC3, cv::Scalar(0.0f, 0.0f, 0.5f));
    evidence_maps(g, inside, static_cast<int>(b) + 1, h, tol)
        .copyTo(fine(cv::Rect(inside.x - region.x, inside.y - region.y, inside.width, inside.height)));
    cv::Mat coarse;
    cv::resize(fine, coarse, cv::Size(region.width / factor, region.height / factor), 0.0, 0.0, cv::INTER_AREA);
    const double x0 = g.x0 + region.x * g.cell;
    const double y0 = g.y0 + region.y * g.cell;
    for (const std::size_t t : type_ids) {
      if (std::abs(types[t].height_m - h) > 1e-6) continue;
      const double area = templates.area_cells(t);
      for (std::size_t k = 0; k < templates.angles(t); ++k) {
        const cv::Mat& tm = templates.tmpl(t, k);
        if (coarse.cols < tm.cols || coarse.rows < tm.rows) continue;
        cv::Mat res;
        cv::matchTemplate(coarse, tm, res, cv::TM_CCORR);
        const int hs = (tm.cols - 1) / 2;
        struct Peak {
          float v;
          int x, y;
        };
        std::vector<Peak> peaks;
        const auto thr = static_cast<float>(0.35 * area);
        for (int y = 0; y < res.rows; ++y) {
          const float* row = res.ptr<float>(y);
          for (int x = 0; x < res.cols; ++x) {
            const float v = row[x];
            if (v < thr) continue;
            bool peak = true;
            for (int dy = -1; dy <= 1 && peak; ++dy) {
              for (int dx = -1; dx <= 1; ++dx) {
                if ((dx == 0 && dy == 0) || y + dy < 0 || x + dx < 0 || y + dy >= res.rows || x + dx >= res.cols) {
                  continue;
                }
                const float u = res.at<float>(y + dy, x + dx);
                // ties go to the first in scan order
                if (u > v || (u == v && (dy < 0 || (dy == 0 && dx < 0)))) {
                  peak = false;
                  break;
                }
              }
            }
            if (peak) peaks.push_back({v, x, y});
          }
        }
        std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& p) {
          return a.v != p.v ? a.v > p.v : (a.y != p.y ? a.y < p.y : a.x < p.x);
        });
        if (peaks.size() > 4) peaks.resize(4);
        for (const Peak& p : peaks) {
          // parabolic sub-cell peak
          auto sub = [&](int x, int y, int dx, int dy) {
            const int xa = x - dx, ya = y - dy, xb = x + dx, yb = y + dy;
            if (xa < 0 || ya < 0 || xb >= res.cols || yb >= res.rows) return 0.0;
            const double l = res.at<float>(ya, xa), c = res.at<float>(y, x), r = res.at<float>(yb, xb);
            const double den = l - 2.0 * c + r;
            return den < 0.0 ? std::clamp(0.5 * (l - r) / den, -0.5, 0.5) : 0.0;
          };
          const double sx = sub(p.x, p.y, 1, 0);
          const double sy = sub(p.x, p.y, 0, 1);
          Placement pl;
          pl.type = t;
          pl.blob = b;
          pl.pose = {x0 + (p.x + hs + 0.5 + sx) * c2, y0 + (p.y + hs + 0.5 + sy) * c2, templates.angle(t, k)};
          pl.score = p.v;
          out.push_back(pl);
        }
      }
    }
  }
  return out;
}

void choose_placements(std::vector<Placement> pool, std::span<const ShapeType> types,
                       const FootprintTemplates& templates, const ViewTest& view, std::vector<std::size_t>& remaining,
                       bool expected_pass, std::vector<Placement>& chosen) {
  const double cell2 = templates.coarse_cell() * templates.coarse_cell();
  std::vector<geom::ConvexPolygon> polys;
  polys.reserve(pool.size());
  for (const Placement& p : pool) polys.push_back(types[p.type].footprint.transformed(p.pose));
  std::vector<double> adjusted(pool.size());
  std::vector<char> alive(pool.size(), 1);
  std::vector<double> visible(pool.size(), -1.0);
  for (std::size_t i = 0; i < pool.size(); ++i) adjusted[i] = pool[i].score;

  auto apply = [&](const geom::ConvexPolygon& sel, double sel_radius, Vec2 sel_pos) {
    for (std::size_t i = 0; i < pool.size(); ++i) {
      if (!alive[i]) continue;
      const ShapeType& t = types[pool[i].type];
      if (geom::norm(pool[i].pose.position() - sel_pos) > t.radius_m + sel_radius) continue;
      const double ov = geom::intersection_area(polys[i].vertices(), sel.vertices());
      if (ov <= 0.0) continue;
      adjusted[i] -= 2.0 * ov / cell2;
      if (ov > 0.3 * std::min(polys[i].area(), sel.area())) alive[i] = 0;
    }
  };
  for (const Placement& c : chosen) {
    apply(types[c.type].footprint.transformed(c.pose), types[c.type].radius_m, c.pose.position());
  }
  for (;;) {
    std::size_t best = pool.size();
    for (std::size_t i = 0; i < pool.size(); ++i) {
      if (!alive[i] || remaining[pool[i].type] == 0) continue;
      const double area = templates.area_cells(pool[i].type);
      if (adjusted[i] < 0.5 * 0.2 * area) {
        alive[i] = 0;
        continue;
      }
      if (best < pool.size() && adjusted[i] <= adjusted[best]) continue;
      if (visible[i] < 0.0) visible[i] = view.visible_share(types[pool[i].type], pool[i].pose);
      if (visible[i] < 0.2 || adjusted[i] < 0.5 * area * visible[i]) continue;
      best = i;
    }
    if (best == pool.size()) return;
    Placement sel = pool[best];
    sel.score = adjusted[best];
    sel.visible_share = visible[best];
    sel.expected = expected_pass;
    chosen.push_back(sel);
    if (remaining[sel.type] != std::numeric_limits<std::size_t>::max()) --remaining[sel.type];
    alive[best] = 0;
    apply(polys[best], types[sel.type].radius_m, sel.pose.position());
  }
}

}  // namespace mog::perception::detail
