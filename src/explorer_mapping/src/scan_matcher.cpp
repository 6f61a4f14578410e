#include "explorer_mapping/scan_matcher.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "ceres_refinement.h"

namespace explorer_mapping
{
namespace
{
constexpr int kMaxLevels = 8;
// Scores closer than this are ties, broken in favour of the candidate nearest the prediction, so
// that a scan that fixes the pose along one direction only (a corridor) keeps the odometry there.
constexpr float kTie = 1e-5f;
}  // namespace

const char* toString(MatchStatus s)
{
  switch (s)
  {
    case MatchStatus::kMatched:
      return "matched";
    case MatchStatus::kLowScore:
      return "low score";
    case MatchStatus::kTooFewPoints:
      return "too few points";
    case MatchStatus::kInvalidInput:
      return "invalid input";
  }
  return "?";
}

bool ScanMatcherParams::validate(std::string* why) const
{
  std::ostringstream s;
  if (!std::isfinite(linear_window) || linear_window < 0.0 || linear_window > 10.0)
    s << "match_linear_window " << linear_window << " must be in [0, 10] [m]";
  else if (!std::isfinite(angular_window) || angular_window < 0.0 || angular_window > M_PI)
    s << "match_angular_window " << angular_window << " must be in [0, pi] [rad]";
  else if (!std::isfinite(angular_step) || angular_step < 0.0 || angular_step > M_PI)
    s << "match_angular_step " << angular_step << " must be in [0, pi] [rad] (0: automatic)";
  else if (levels < 1 || levels > kMaxLevels)
    s << "match_levels " << levels << " must be in [1, " << kMaxLevels << "]";
  else if (!std::isfinite(min_score) || min_score < 0.0 || min_score > 1.0)
    s << "match_min_score " << min_score << " must be in [0, 1]";
  else if (min_points < 1)
    s << "match_min_points " << min_points << " must be >= 1";
  else if (!std::isfinite(max_range) || max_range < 0.0)
    s << "match_max_range " << max_range << " must be >= 0 [m] (0: the scan's range_max)";
  else if (!std::isfinite(unknown_probability) || unknown_probability <= 0.0 || unknown_probability >= 1.0)
    s << "match_unknown_probability " << unknown_probability << " must be in (0, 1)";
  else if (!std::isfinite(translation_prior_weight) || translation_prior_weight < 0.0)
    s << "match_translation_prior_weight " << translation_prior_weight << " must be >= 0 [1/m]";
  else if (!std::isfinite(rotation_prior_weight) || rotation_prior_weight < 0.0)
    s << "match_rotation_prior_weight " << rotation_prior_weight << " must be >= 0 [1/rad]";
  else if (!std::isfinite(refine_translation_weight) || refine_translation_weight < 0.0)
    s << "match_refine_translation_weight " << refine_translation_weight << " must be >= 0";
  else if (!std::isfinite(refine_rotation_weight) || refine_rotation_weight < 0.0)
    s << "match_refine_rotation_weight " << refine_rotation_weight << " must be >= 0";
  else if (refine_max_iterations < 1 || refine_max_iterations > 1000)
    s << "match_refine_max_iterations " << refine_max_iterations << " must be in [1, 1000]";
  if (why)
    *why = s.str();
  return s.str().empty();
}

CorrelativeScanMatcher::CorrelativeScanMatcher(const ScanMatcherParams& params) : params_(params)
{
  std::string why;
  if (!params_.validate(&why))
    throw std::invalid_argument("CorrelativeScanMatcher: " + why);
  probability_lut_.resize(65536);
  for (int v = -32768; v <= 32767; ++v)
  {
    const double l = v / LogOddsMapper::kUnitsPerLogOdds;
    const double p = v == 0 ? params_.unknown_probability : probability(l);
    probability_lut_[static_cast<std::size_t>(v + 32768)] =
        static_cast<float>(std::max(p, params_.unknown_probability));
  }
}

float CorrelativeScanMatcher::score(int level, const Candidate& c) const
{
  const float* t = tables_[static_cast<std::size_t>(level)].data() + c.ox + c.oy * stride_;
  float sum = 0.0f;
  for (int idx : rotated_[static_cast<std::size_t>(c.angle)])
    sum += t[idx];
  return sum / static_cast<float>(rotated_[static_cast<std::size_t>(c.angle)].size());
}

float CorrelativeScanMatcher::prior(int angle, int ox, int oy, int span) const
{
  auto nearest = [span](int o) { return o > 0 ? o : (o + span - 1 < 0 ? o + span - 1 : 0); };
  const double dx = nearest(ox) * resolution_, dy = nearest(oy) * resolution_;
  const double wt = params_.translation_prior_weight, wr = params_.rotation_prior_weight;
  const double a = angles_[static_cast<std::size_t>(angle)];
  return static_cast<float>(std::exp(-wt * wt * (dx * dx + dy * dy) - wr * wr * a * a));
}

void CorrelativeScanMatcher::search(int level, std::vector<Candidate>& candidates, Candidate& best, long long& scored)
{
  const int centre = static_cast<int>(angles_.size() / 2);
  auto cost = [centre](const Candidate& c) {
    return c.ox * c.ox + c.oy * c.oy + (c.angle - centre) * (c.angle - centre);
  };
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  for (const Candidate& c : candidates)
  {
    if (c.score < best.score - kTie)
      break;  // sorted: every later bound is lower still
    if (c.raw < params_.min_score)
      continue;  // no pose under this one reaches min_score
    if (level == 0)
    {
      if (c.score > best.score + kTie || best.angle < 0 || cost(c) < cost(best))
        best = c;
      continue;
    }
    const int half = 1 << (level - 1);
    std::vector<Candidate> children;
    children.reserve(4);
    for (int dy = 0; dy <= half; dy += half)
      for (int dx = 0; dx <= half; dx += half)
      {
        Candidate k{c.angle, c.ox + dx, c.oy + dy, 0.0f, 0.0f};
        if (k.ox > window_cells_ || k.oy > window_cells_)
          continue;
        k.raw = score(level - 1, k);
        k.score = k.raw * prior(k.angle, k.ox, k.oy, half);
        ++scored;
        children.push_back(k);
      }
    search(level - 1, children, best, scored);
  }
}

MatchResult CorrelativeScanMatcher::match(const LogOddsMapper& map, const explorer_core::Pose2D& predicted,
                                          const RangeScan& scan)
{
  MatchResult r;
  r.pose = predicted;
  if (!checkScan(scan, &r.why))
  {
    r.why = "scan: " + r.why;
    return r;
  }
  if (!explorer_core::isFinite(predicted))
  {
    std::ostringstream s;
    s << "predicted pose (" << predicted.x << ", " << predicted.y << ", " << predicted.yaw << ") is not finite";
    r.why = s.str();
    return r;
  }

  // Usable returns in the sensor frame.
  points_.clear();
  double max_r = 0.0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i)
  {
    const double range = scan.ranges[i];
    if (!std::isfinite(range) || range < scan.range_min || range >= scan.range_max ||
        (params_.max_range > 0.0 && range > params_.max_range))
      continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    points_.emplace_back(static_cast<float>(range * std::cos(a)), static_cast<float>(range * std::sin(a)));
    max_r = std::max(max_r, range);
  }
  r.points = static_cast<int>(points_.size());
  if (r.points < params_.min_points)
  {
    r.status = MatchStatus::kTooFewPoints;
    std::ostringstream s;
    s << r.points << " usable returns of " << scan.ranges.size() << " beams (match_min_points "
      << params_.min_points << ")";
    r.why = s.str();
    return r;
  }
  r.status = MatchStatus::kLowScore;
  if (map.scansIntegrated() == 0)
  {
    r.score = params_.unknown_probability;
    return r;
  }

  const auto& g = map.geometry();
  const double res = g.resolution;
  // Headings: the step moves a return at max_r by one cell (the chord of angle step is res).
  double step = params_.angular_step;
  if (step <= 0.0)
    step = max_r > res ? std::acos(1.0 - res * res / (2.0 * max_r * max_r)) : params_.angular_window;
  const int n_half = step > 0.0 ? static_cast<int>(std::ceil(params_.angular_window / step - 1e-9)) : 0;
  angles_.clear();
  for (int k = -n_half; k <= n_half; ++k)
    angles_.push_back(n_half > 0 ? k * params_.angular_window / n_half : 0.0);
  window_cells_ = static_cast<int>(std::ceil(params_.linear_window / res - 1e-9));
  resolution_ = res;

  // The box every return of every candidate can reach, plus the top/right reach of the coarsest table.
  const int levels = params_.levels;
  const int top = 1 << (levels - 1);
  const int reach = static_cast<int>(std::ceil(max_r / res)) + 2 + window_cells_;
  const explorer_core::Cell pc = g.worldToCell(predicted.x, predicted.y);
  CellBox box;
  box.min_x = pc.x - reach;
  box.min_y = pc.y - reach;
  box.max_x = pc.x + reach + top;
  box.max_y = pc.y + reach + top;
  stride_ = box.max_x - box.min_x + 1;
  const int bh = box.max_y - box.min_y + 1;

  // Level 0: hit probabilities; level d from d-1 by the doubling trick (max of two shifted copies per axis).
  map.readRegion(box, region_);
  tables_.resize(static_cast<std::size_t>(levels));
  const std::size_t n = region_.size();
  tables_[0].resize(n);
  for (std::size_t i = 0; i < n; ++i)
    tables_[0][i] = probability_lut_[static_cast<std::size_t>(region_[i] + 32768)];
  std::vector<float> tmp(n);
  for (int d = 1; d < levels; ++d)
  {
    const int half = 1 << (d - 1);
    const std::vector<float>& prev = tables_[static_cast<std::size_t>(d - 1)];
    std::vector<float>& cur = tables_[static_cast<std::size_t>(d)];
    cur.resize(n);
    for (int y = 0; y < bh; ++y)
    {
      const float* row = prev.data() + static_cast<std::size_t>(y) * stride_;
      float* out = tmp.data() + static_cast<std::size_t>(y) * stride_;
      for (int x = 0; x < stride_; ++x)
        out[x] = x + half < stride_ ? std::max(row[x], row[x + half]) : row[x];
    }
    for (int y = 0; y < bh; ++y)
    {
      const float* a = tmp.data() + static_cast<std::size_t>(y) * stride_;
      const float* b = y + half < bh ? a + static_cast<std::size_t>(half) * stride_ : a;
      float* out = cur.data() + static_cast<std::size_t>(y) * stride_;
      for (int x = 0; x < stride_; ++x)
        out[x] = std::max(a[x], b[x]);
    }
  }

  // Rasterise the returns once per heading, relative to the box (translation 0 = the prediction).
  rotated_.resize(angles_.size());
  const double gx = (predicted.x - g.origin_x) / res - box.min_x;
  const double gy = (predicted.y - g.origin_y) / res - box.min_y;
  for (std::size_t k = 0; k < angles_.size(); ++k)
  {
    const double c = std::cos(predicted.yaw + angles_[k]), s = std::sin(predicted.yaw + angles_[k]);
    std::vector<int>& idx = rotated_[k];
    idx.resize(points_.size());
    for (std::size_t i = 0; i < points_.size(); ++i)
    {
      const double px = points_[i].first, py = points_[i].second;
      const int cx = static_cast<int>(std::floor(gx + (c * px - s * py) / res));
      const int cy = static_cast<int>(std::floor(gy + (s * px + c * py) / res));
      idx[i] = cx + cy * stride_;
    }
  }

  // Branch and bound from the coarsest level.
  std::vector<Candidate> coarse;
  for (std::size_t k = 0; k < angles_.size(); ++k)
    for (int oy = -window_cells_; oy <= window_cells_; oy += top)
      for (int ox = -window_cells_; ox <= window_cells_; ox += top)
      {
        Candidate c{static_cast<int>(k), ox, oy, 0.0f, 0.0f};
        c.raw = score(levels - 1, c);
        c.score = c.raw * prior(c.angle, ox, oy, top);
        coarse.push_back(c);
      }
  r.candidates = static_cast<long long>(coarse.size());
  // The best pose with the prior among those whose own score reaches min_score.
  Candidate best{-1, 0, 0, 0.0f, 0.0f};
  search(levels - 1, coarse, best, r.candidates);

  if (best.angle < 0)
  {
    r.score = score(0, Candidate{n_half, 0, 0, 0.0f, 0.0f});
    return r;
  }
  r.status = MatchStatus::kMatched;
  r.score = best.raw;
  r.pose.x = predicted.x + best.ox * res;
  r.pose.y = predicted.y + best.oy * res;
  r.pose.yaw = explorer_core::normalizeAngle(predicted.yaw + angles_[static_cast<std::size_t>(best.angle)]);
  r.lattice_pose = r.pose;
  if (params_.refine)
  {
    const internal::SmoothGridView view{tables_[0].data(), stride_, bh, g.origin_x + box.min_x * res,
                                        g.origin_y + box.min_y * res, res};
    const internal::Refinement ref =
        internal::refineOnSmoothGrid(view, points_, r.pose, predicted, params_.refine_translation_weight,
                                     params_.refine_rotation_weight, params_.refine_max_iterations);
    const double moved = std::hypot(ref.pose.x - r.pose.x, ref.pose.y - r.pose.y);
    const double turned = std::abs(explorer_core::normalizeAngle(ref.pose.yaw - r.pose.yaw));
    if (ref.converged && moved <= 2.0 * res && turned <= 2.0 * step)
    {
      r.pose = ref.pose;
      r.refined = true;
    }
  }
  return r;
}

}  // namespace explorer_mapping
