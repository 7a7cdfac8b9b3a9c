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
    const auto* ed = g.edge.ptr<std::uint8_t>(gr);
    auto* out = m.ptr<cv::Vec3f>(r);
    for (int c = 0; c < region.width; ++c) {
      const int gc = region.x + c;
      cv::Vec3f v(0.0f, 0.0f, 0.0f);
      if (bl[gc] == blob_label && ed[gc] != 0) {
        // a dark cell: a gap or a wall, evidence of an outline
        v = {-2.0f, 1.0f, 1.0f};
      } else if (bl[gc] == blob_label) {
        const double ch = static_cast<double>(hh[gc]);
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
      const double gxc = static_cast<double>(x[c]), gyc = static_cast<double>(y[c]);
      const double m2 = gxc * gxc + gyc * gyc;
      if (m2 < 0.09) continue;
      const double m = std::sqrt(m2);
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
    if (peaks == 5 || votes[k] <= 0.0) break;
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
    std::vector<SparseTemplate> mats;
    std::vector<double> angs;
    double area = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double a = static_cast<double>(k) * step;
      const geom::ConvexPolygon p = t.footprint.transformed({0.0, 0.0, a});
      SparseTemplate st;
      st.half = hs;
      double sum_in = 0.0;
      for (int r = -hs; r <= hs; ++r) {
        for (int c = -hs; c <= hs; ++c) {
          const Vec2 q{c * cell_, r * cell_};
          const double sd = signed_distance(p.vertices(), q);
          const double in = soft(0.5 + sd / cell_);
          const double core = soft(0.5 + (sd - band_m) / cell_);
          const double outer = soft(0.5 + (sd + band_m) / cell_);
          sum_in += in;
          if (outer <= 0.0) continue;
          st.taps.push_back({c, r, static_cast<float>(core), static_cast<float>(in - core),
                             static_cast<float>(ring_weight * (outer - in))});
        }
      }
      area = sum_in;
      mats.push_back(std::move(st));
      angs.push_back(a);
    }
    templates_.push_back(std::move(mats));
    angles_.push_back(std::move(angs));
    areas_.push_back(area);
  }
}

std::vector<Placement> search_blob(const Grid& g, std::span<const Blob> blobs, std::size_t b,
                                   std::span<const ShapeType> types, std::span<const std::size_t> type_ids_all,
                                   const FootprintTemplates& templates, double tol) {
  std::vector<Placement> out;
  if (type_ids_all.empty()) return out;
  const double c2 = templates.coarse_cell();
  const int factor = std::max(1, static_cast<int>(std::lround(c2 / g.cell)));
  const int label = static_cast<int>(b) + 1;
  const cv::Rect grid_rect(0, 0, g.cols, g.rows);

  // open: the blob reaches unknown cells (the view's edge, a large hole), so it may be
  // part of a larger footprint and centroids may lie outside it
  std::size_t unknown_near = 0;
  {
    const cv::Rect near = cv::Rect(blobs[b].box.x - 4, blobs[b].box.y - 4, blobs[b].box.width + 8, blobs[b].box.height + 8);
    if ((near & grid_rect) != near) unknown_near = blobs[b].cells;
    const cv::Rect in = near & grid_rect;
    for (int r = in.y; r < in.y + in.height; ++r) {
      for (int c = in.x; c < in.x + in.width; ++c) {
        if (g.label.at<std::uint8_t>(r, c) == kUnknown) ++unknown_near;
      }
    }
  }
  const bool open = static_cast<double>(unknown_near) > 0.02 * static_cast<double>(blobs[b].cells);
  // types too large for a closed blob are not sought
  const double blob_area = static_cast<double>(blobs[b].cells) * g.cell * g.cell;
  std::vector<std::size_t> type_ids;
  for (const std::size_t t : type_ids_all) {
    if (open || types[t].footprint.area() <= 1.35 * blob_area + 5e-5) type_ids.push_back(t);
  }
  if (type_ids.empty()) return out;

  int half = 0;
  double radius = 0.0;
  for (const std::size_t t : type_ids) {
    half = std::max(half, templates.tmpl(t, 0).half);
    radius = std::max(radius, types[t].radius_m);
  }
  const int reach = open ? static_cast<int>(std::ceil(0.6 * radius / c2)) : 1;  // coarse cells
  const int pad = (half + reach + 2) * factor;
  cv::Rect region = blobs[b].box;
  region.x -= pad;
  region.y -= pad;
  region.width += 2 * pad;
  region.height += 2 * pad;
  region.width += (factor - region.width % factor) % factor;
  region.height += (factor - region.height % factor) % factor;
  const cv::Rect inside = region & grid_rect;
  if (inside.area() == 0) return out;
  const int wc = region.width / factor;
  const int hc = region.height / factor;

  // centres worth scoring: a footprint's centroid lies at least its centre depth inside
  // it, so inside the blob (with unknown cells, when open) by about as much; `depth` is
  // each coarse cell's largest distance to the outside (m)
  cv::Mat depth(hc, wc, CV_32F, cv::Scalar(0.0));
  {
    cv::Mat mask(region.height, region.width, CV_8U, cv::Scalar(open ? 255 : 0));
    for (int r = inside.y; r < inside.y + inside.height; ++r) {
      for (int c = inside.x; c < inside.x + inside.width; ++c) {
        const bool in = g.blob.at<std::int32_t>(r, c) == label || (open && g.label.at<std::uint8_t>(r, c) == kUnknown);
        mask.at<std::uint8_t>(r - region.y, c - region.x) = in ? 255 : 0;
      }
    }
    cv::Mat dist;
    cv::distanceTransform(mask, dist, cv::DIST_L2, cv::DIST_MASK_5);
    for (int r = 0; r < region.height; ++r) {
      const float* d = dist.ptr<float>(r);
      float* out_row = depth.ptr<float>(r / factor);
      for (int c = 0; c < region.width; ++c) {
        out_row[c / factor] = std::max(out_row[c / factor], d[c] * static_cast<float>(g.cell));
      }
    }
  }

  // the blob's outlines, and those of its tops without its low cells (gaps between
  // neighbours)
  std::vector<Segment> segments;
  {
    cv::Mat mask(inside.height, inside.width, CV_8U, cv::Scalar(0));
    cv::Mat tops(inside.height, inside.width, CV_8U, cv::Scalar(0));
    const auto low = static_cast<float>(0.6 * blobs[b].top_height_m);
    for (int r = 0; r < inside.height; ++r) {
      for (int c = 0; c < inside.width; ++c) {
        if (g.blob.at<std::int32_t>(inside.y + r, inside.x + c) != label) continue;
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
  const double x0 = g.x0 + region.x * g.cell;
  const double y0 = g.y0 + region.y * g.cell;
  cv::Mat res(hc, wc, CV_32F);
  for (const double h : heights) {
    cv::Mat fine(region.height, region.width, CV_32FC3, cv::Scalar(0.0, 0.0, 0.5));
    evidence_maps(g, inside, label, h, tol)
        .copyTo(fine(cv::Rect(inside.x - region.x, inside.y - region.y, inside.width, inside.height)));
    cv::Mat coarse;
    cv::resize(fine, coarse, cv::Size(wc, hc), 0.0, 0.0, cv::INTER_AREA);
    for (const std::size_t t : type_ids) {
      if (std::abs(types[t].height_m - h) > 1e-6) continue;
      const double area = templates.area_cells(t);
      // the centroid's distance to the footprint's outline, less a margin for ragged blobs
      double centre_depth = std::numeric_limits<double>::infinity();
      {
        const auto v = types[t].footprint.vertices();
        for (std::size_t e = 0; e < v.size(); ++e) {
          const Vec2 d = v[(e + 1) % v.size()] - v[e];
          centre_depth = std::min(centre_depth, std::abs(geom::cross(d, Vec2{} - v[e])) / geom::norm(d));
        }
      }
      const auto min_depth = static_cast<float>(centre_depth - 0.0025);
      const int th = templates.tmpl(t, 0).half;
      std::vector<cv::Point> centre_cells;
      for (int r = th; r < hc - th; ++r) {
        const float* d = depth.ptr<float>(r);
        for (int c = th; c < wc - th; ++c) {
          if (d[c] > 0.0f && d[c] >= min_depth) centre_cells.emplace_back(c, r);
        }
      }
      if (centre_cells.empty()) continue;
      for (const std::size_t k : angle_hypotheses(types[t], templates, t, segments)) {
        const SparseTemplate& st = templates.tmpl(t, k);
        res.setTo(cv::Scalar(-1e9));
        for (const cv::Point& p : centre_cells) {
          float sum = 0.0f;
          for (const SparseTemplate::Tap& tap : st.taps) {
            const cv::Vec3f& m = coarse.ptr<cv::Vec3f>(p.y + tap.dy)[p.x + tap.dx];
            sum += tap.core * m[0] + tap.band * m[1] + tap.ring * m[2];
          }
          res.at<float>(p.y, p.x) = sum;
        }
        struct Peak {
          float v;
          int x, y;
        };
        std::vector<Peak> peaks;
        const auto thr = static_cast<float>(0.35 * area);
        for (const cv::Point& p : centre_cells) {
          const float v = res.at<float>(p.y, p.x);
          if (v < thr) continue;
          bool peak = true;
          for (int dy = -1; dy <= 1 && peak; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
              if (dx == 0 && dy == 0) continue;
              const float u = res.at<float>(p.y + dy, p.x + dx);
              // ties go to the first in scan order
              if (u > v || (u == v && (dy < 0 || (dy == 0 && dx < 0)))) {
                peak = false;
                break;
              }
            }
          }
          if (peak) peaks.push_back({v, p.x, p.y});
        }
        std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& q) {
          return a.v != q.v ? a.v > q.v : (a.y != q.y ? a.y < q.y : a.x < q.x);
        });
        if (peaks.size() > 8) peaks.resize(8);
        for (const Peak& p : peaks) {
          // parabolic sub-cell peak
          auto sub = [&](int x, int y, int dx, int dy) {
            const double l = static_cast<double>(res.at<float>(y - dy, x - dx)), c = static_cast<double>(res.at<float>(y, x)),
                         r = static_cast<double>(res.at<float>(y + dy, x + dx));
            if (l < -1e8 || r < -1e8) return 0.0;
            const double den = l - 2.0 * c + r;
            return den < 0.0 ? std::clamp(0.5 * (l - r) / den, -0.5, 0.5) : 0.0;
          };
          Placement pl;
          pl.type = t;
          pl.blob = b;
          pl.pose = {x0 + (p.x + 0.5 + sub(p.x, p.y, 1, 0)) * c2, y0 + (p.y + 0.5 + sub(p.x, p.y, 0, 1)) * c2,
                     templates.angle(t, k)};
          pl.score = static_cast<double>(p.v);
          out.push_back(pl);
        }
      }
    }
  }
  return out;
}

namespace {

// Largest penetration (m) of two chosen footprints: the coarse search's position and
// angle errors (a 2 mm cell, a 3 degree step) let true neighbours 1 mm apart overlap by
// about this much before refinement.
constexpr double kMaxSearchOverlap = 0.0025;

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
      // solid objects do not overlap: beyond the search's own error (a coarse cell and an
      // angle step), a candidate that overlaps a chosen one is out
      if (ov > 0.3 * std::min(polys[i].area(), sel.area()) ||
          geom::minimum_translation(sel.vertices(), polys[i].vertices()).depth_m > kMaxSearchOverlap) {
        alive[i] = 0;
      }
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
      // the best fit next: the highest score per footprint cell (a true piece's outline
      // lies on edges; a larger footprint laid over several pieces has its outline on
      // their tops), so that tilings of small pieces are not broken up by large ones
      std::size_t best = pool.size();
      double best_quality = 0.0;
      for (std::size_t i = 0; i < pool.size(); ++i) {
        if (!alive[i] || remaining[pool[i].type] == 0) continue;
        const double quality = adjusted[i] / templates.area_cells(pool[i].type);
        if (best < pool.size() && quality <= best_quality) continue;
        if (!acceptable(i, adjusted[i])) continue;
        best = i;
        best_quality = quality;
      }
      if (best == pool.size()) return total;
      take(best);
    }
  }
};

}  // namespace

void choose_placements(const std::vector<Placement>& pool, std::span<const ShapeType> types,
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
    // the best of each type first: a type whose copies tile the blob may never be the
    // strongest single candidate (two bars side by side hold a shorter, wider block)
    // (the three best places of each, 3 mm apart or more: the best place of a bar among
    // two touching ones straddles both)
    std::vector<std::size_t> firsts;
    for (const std::size_t i : order) {
      if (!alive[i] || remaining[sub[i].type] == 0) continue;
      std::size_t same = 0;
      bool near = false;
      for (const std::size_t f : firsts) {
        if (sub[f].type != sub[i].type) continue;
        ++same;
        near = near || geom::norm(sub[f].pose.position() - sub[i].pose.position()) < 0.003;
      }
      if (same < 3 && !near) firsts.push_back(i);
    }
    const std::size_t per_type = firsts.size();
    for (const std::size_t i : order) {
      if (firsts.size() >= per_type + 6) break;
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
