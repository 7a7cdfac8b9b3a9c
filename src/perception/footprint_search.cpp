#include "footprint_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <cstdio>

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
        // a top cell in the ring: the outline runs through an object's top (a touching
        // neighbour of the same colour, or a wrong placement)
        v = {top ? 1.0f : (tall ? -2.0f : -1.0f), tall ? -2.0f : 1.0f, top ? -1.0f : 0.5f};
      } else if (lab[gc] == kObject) {
        v = {-2.0f, -1.0f, 1.0f};
      } else if (lab[gc] == kTable) {
        v = {-2.0f, -1.5f, 1.0f};
      } else {
        v = {0.0f, 0.0f, 0.5f};
      }
      out[c] = v;
    }
  }
  return m;
}

// Directions of the outlines of `mask` (cells): the edge direction (rad) at each cell
// where the blurred mask's gradient is strong, weighted by its magnitude. A blur of 1.5
// cells averages the outline's raggedness (mixed pixels, walls, dropouts).
struct Segment {
  double direction = 0.0;
  double length = 0.0;
};
void outline_segments(const cv::Mat& mask, std::vector<Segment>& out) {
  cv::Mat f, gx, gy;
  mask.convertTo(f, CV_32F);
  cv::GaussianBlur(f, f, cv::Size(0, 0), 1.5);
  cv::Sobel(f, gx, CV_32F, 1, 0, 3);
  cv::Sobel(f, gy, CV_32F, 0, 1, 3);
  for (int r = 0; r < f.rows; ++r) {
    const float* x = gx.ptr<float>(r);
    const float* y = gy.ptr<float>(r);
    for (int c = 0; c < f.cols; ++c) {
      const double m = std::hypot(static_cast<double>(x[c]), static_cast<double>(y[c]));
      if (m < 0.3) continue;
      out.push_back({std::atan2(static_cast<double>(y[c]), static_cast<double>(x[c])) + 0.5 * 3.141592653589793, m});
    }
  }
}

// The template angles worth trying for type t: the peaks of the votes of the outline's
// segments (each aligns one footprint edge with it), with their neighbours.
std::vector<std::size_t> angle_hypotheses(const ShapeType& t, const FootprintTemplates& templates, std::size_t ti,
                                          std::span<const Segment> segments) {
  const std::size_t n = templates.angles(ti);
  std::vector<std::size_t> all(n);
  for (std::size_t k = 0; k < n; ++k) all[k] = k;
  if (n <= 12 || segments.empty()) return all;
  const double period = t.period_rad();
  const double step = period / static_cast<double>(n);
  std::vector<double> votes(n, 0.0);
  const auto v = t.footprint.vertices();
  for (std::size_t e = 0; e < v.size(); ++e) {
    const Vec2 d = v[(e + 1) % v.size()] - v[e];
    const double psi = std::atan2(d.y, d.x);
    for (const Segment& s : segments) {
      for (const double flip : {0.0, 3.141592653589793}) {
        double a = std::fmod(s.direction + flip - psi, period);
        if (a < 0.0) a += period;
        const auto b = static_cast<std::size_t>(std::lround(a / step)) % n;
        votes[b] += s.length;
        votes[(b + 1) % n] += 0.5 * s.length;
        votes[(b + n - 1) % n] += 0.5 * s.length;
      }
    }
  }
  std::vector<std::size_t> order(all);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return votes[a] > votes[b]; });
  std::vector<char> take(n, 0);
  std::size_t peaks = 0;
  for (const std::size_t k : order) {
    if (peaks == 6 || votes[k] <= 0.0) break;
    if (take[k]) continue;
    take[k] = 1;
    take[(k + 1) % n] = 1;
    take[(k + n - 1) % n] = 1;
    ++peaks;
  }
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < n; ++k) {
    if (take[k]) out.push_back(k);
  }
  return out;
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

  // the blob's outlines, and those of its tops without its low cells (gaps between
  // neighbours)
  std::vector<Segment> segments;
  {
    cv::Mat mask(inside.height, inside.width, CV_8U, cv::Scalar(0));
    cv::Mat tops(inside.height, inside.width, CV_8U, cv::Scalar(0));
    const auto low = static_cast<float>(0.6 * blobs[b].top_height_m);
    for (int r = 0; r < inside.height; ++r) {
      for (int c = 0; c < inside.width; ++c) {
        if (g.blob.at<std::int32_t>(inside.y + r, inside.x + c) != static_cast<int>(b) + 1) continue;
        mask.at<std::uint8_t>(r, c) = 1;
        if (g.height.at<float>(inside.y + r, inside.x + c) >= low) tops.at<std::uint8_t>(r, c) = 1;
      }
    }
    outline_segments(mask, segments);
    outline_segments(tops, segments);

  }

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
      for (const std::size_t k : angle_hypotheses(types[t], templates, t, segments)) {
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
        const auto thr = static_cast<float>(std::getenv("MOG_DBG") ? 0.0 : 0.35 * area);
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

namespace {

// One greedy explanation of a set of candidates: repeatedly the best one (its score less
// three times its overlap with those already chosen, in coarse cells: the overlapped cells
// turn from explained to wrongly covered) while it scores at least half its visible area.
struct Greedy {
  std::span<const Placement> pool;
  std::span<const geom::ConvexPolygon> polys;
  std::span<const ShapeType> types;
  const FootprintTemplates& templates;
  std::vector<double>& visible;  // cached per candidate, -1: not yet known
  const ViewTest& view;

  void apply(std::vector<double>& adjusted, std::vector<char>& alive, const geom::ConvexPolygon& sel, double sel_radius,
             Vec2 sel_pos) const {
    const double cell2 = templates.coarse_cell() * templates.coarse_cell();
    for (std::size_t i = 0; i < pool.size(); ++i) {
      if (!alive[i]) continue;
      const ShapeType& t = types[pool[i].type];
      if (geom::norm(pool[i].pose.position() - sel_pos) > t.radius_m + sel_radius) continue;
      const double ov = geom::intersection_area(polys[i].vertices(), sel.vertices());
      if (ov <= 0.0) continue;
      adjusted[i] -= 3.0 * ov / cell2;
      if (ov > 0.3 * std::min(polys[i].area(), sel.area())) alive[i] = 0;
    }
  }

  bool acceptable(std::size_t i, double adjusted) const {
    const double area = templates.area_cells(pool[i].type);
    if (adjusted < 0.1 * area) return false;
    if (visible[i] < 0.0) visible[i] = view.visible_share(types[pool[i].type], pool[i].pose);
    return visible[i] >= 0.2 && adjusted >= 0.5 * area * visible[i];
  }

  // Runs from `adjusted`/`alive` (copies), `first` forced when acceptable; returns the
  // chosen candidates (indices, adjusted scores) and their total.
  double run(std::vector<double> adjusted, std::vector<char> alive, std::vector<std::size_t> remaining,
             std::size_t first, std::vector<std::pair<std::size_t, double>>& picked) const {
    picked.clear();
    double total = 0.0;
    auto take = [&](std::size_t i) {
      picked.emplace_back(i, adjusted[i]);
      total += adjusted[i];
      if (remaining[pool[i].type] != std::numeric_limits<std::size_t>::max()) --remaining[pool[i].type];
      alive[i] = 0;
      apply(adjusted, alive, polys[i], types[pool[i].type].radius_m, pool[i].pose.position());
    };
    if (first < pool.size()) {
      if (!alive[first] || remaining[pool[first].type] == 0 || !acceptable(first, adjusted[first])) return -1.0;
      take(first);
    }
    for (;;) {
      std::size_t best = pool.size();
      for (std::size_t i = 0; i < pool.size(); ++i) {
        if (!alive[i] || remaining[pool[i].type] == 0) continue;
        if (best < pool.size() && adjusted[i] <= adjusted[best]) continue;
        if (!acceptable(i, adjusted[i])) continue;
        best = i;
      }
      if (best == pool.size()) return total;
      take(best);
    }
  }
};

}  // namespace

void choose_placements(std::vector<Placement> pool, std::span<const ShapeType> types,
                       const FootprintTemplates& templates, const ViewTest& view, std::vector<std::size_t>& remaining,
                       bool expected_pass, std::vector<Placement>& chosen) {
  // blob by blob, the largest first; in each, the best of greedy runs that start from
  // each of the strongest distinct candidates (a large footprint that fits inside the union
  // of smaller neighbours is a first choice greedy would take and never undo)
  std::vector<std::size_t> blob_ids;
  for (const Placement& p : pool) {
    if (std::find(blob_ids.begin(), blob_ids.end(), p.blob) == blob_ids.end()) blob_ids.push_back(p.blob);
  }
  std::sort(blob_ids.begin(), blob_ids.end());
  for (const std::size_t b : blob_ids) {
    std::vector<Placement> sub;
    for (const Placement& p : pool) {
      if (p.blob == b) sub.push_back(p);
    }
    std::vector<geom::ConvexPolygon> polys;
    polys.reserve(sub.size());
    for (const Placement& p : sub) polys.push_back(types[p.type].footprint.transformed(p.pose));
    std::vector<double> visible(sub.size(), -1.0);
    const Greedy greedy{sub, polys, types, templates, visible, view};
    std::vector<double> adjusted(sub.size());
    std::vector<char> alive(sub.size(), 1);
    for (std::size_t i = 0; i < sub.size(); ++i) adjusted[i] = sub[i].score;
    for (const Placement& c : chosen) {
      greedy.apply(adjusted, alive, types[c.type].footprint.transformed(c.pose), types[c.type].radius_m, c.pose.position());
    }
    // the first choices: the strongest candidates of distinct types or places
    std::vector<std::size_t> order(sub.size());
    for (std::size_t i = 0; i < sub.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) { return adjusted[a] > adjusted[c]; });
    std::vector<std::size_t> firsts;
    for (const std::size_t i : order) {
      if (firsts.size() == 8) break;
      if (!alive[i] || remaining[sub[i].type] == 0) continue;
      bool distinct = true;
      for (const std::size_t f : firsts) {
        if (sub[f].type == sub[i].type && geom::norm(sub[f].pose.position() - sub[i].pose.position()) < 0.004) distinct = false;
      }
      if (distinct) firsts.push_back(i);
    }
    std::vector<std::pair<std::size_t, double>> best_pick, pick;
    double best_total = -1.0;
    for (const std::size_t f : firsts) {
      const double total = greedy.run(adjusted, alive, remaining, f, pick);
      if (total > best_total + 1e-9) {
        best_total = total;
        best_pick = pick;
      }
    }
    for (const auto& [i, score] : best_pick) {
      Placement sel = sub[i];
      sel.score = score;
      sel.visible_share = visible[i];
      sel.expected = expected_pass;
      chosen.push_back(sel);
      if (remaining[sel.type] != std::numeric_limits<std::size_t>::max()) --remaining[sel.type];
    }
  }
}

}  // namespace mog::perception::detail
