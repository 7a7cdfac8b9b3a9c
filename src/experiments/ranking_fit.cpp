#include "mog/experiments/ranking_fit.hpp"

#include <xgboost/c_api.h>

#include <charconv>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "mog/io/json_read.hpp"
#include "mog/model/input_error.hpp"

namespace mog::experiments {

namespace {

void check(int status) {
  if (status != 0) throw std::runtime_error(std::string("XGBoost: ") + XGBGetLastError());
}

struct MatrixDeleter {
  void operator()(void* h) const { XGDMatrixFree(h); }
};
struct BoosterDeleter {
  void operator()(void* h) const { XGBoosterFree(h); }
};

std::string exact(double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

std::string header() {
  std::string h = "objects,scene,candidate,admissible,verdict";
  for (const std::string_view n : grasp::kFeatureNames) {
    h += ',';
    h += n;
  }
  return h;
}

// a number of the base score, which XGBoost's JSON writes as a string ("5E-1").
double json_number(const io::Json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) throw std::runtime_error("XGBoost model: bad number " + s);
  return v;
}

// XGBoost's JSON model (format "json") as our trees: a leaf's value is its
// split_condition; yes is the left child (value < threshold).
grasp::SuccessModel from_xgboost_json(const io::Json& doc, std::string about) {
  const io::Json& learner = doc.at("learner");
  const double base_score = json_number(learner.at("learner_model_param").at("base_score"));
  if (!(base_score > 0.0 && base_score < 1.0)) throw std::runtime_error("XGBoost model: base score out of (0, 1)");
  std::vector<grasp::SuccessModel::Tree> trees;
  for (const io::Json& t : learner.at("gradient_booster").at("model").at("trees")) {
    const auto& left = t.at("left_children");
    const auto& right = t.at("right_children");
    const auto& index = t.at("split_indices");
    const auto& cond = t.at("split_conditions");
    grasp::SuccessModel::Tree tree(left.size());
    for (std::size_t i = 0; i < tree.size(); ++i) {
      grasp::SuccessModel::Node& n = tree[i];
      if (left[i].get<int>() == -1) {
        n.value = static_cast<float>(cond[i].get<double>());
      } else {
        n.feature = index[i].get<std::int32_t>();
        n.threshold = static_cast<float>(cond[i].get<double>());
        n.yes = left[i].get<std::int32_t>();
        n.no = right[i].get<std::int32_t>();
      }
    }
    trees.push_back(std::move(tree));
  }
  return {std::move(about), std::log(base_score / (1.0 - base_score)), std::move(trees)};
}

}  // namespace

RankingFit fit_success_model(std::span<const LabelledCandidate> data, const RankingFitOptions& o, std::string about) {
  std::vector<float> x;
  std::vector<float> y;
  std::vector<const LabelledCandidate*> used;
  for (const LabelledCandidate& c : data) {
    if (!c.admissible || c.verdict == physics::Verdict::inconclusive) continue;
    for (const double f : c.features) x.push_back(static_cast<float>(f));
    y.push_back(c.verdict == physics::Verdict::success ? 1.0f : 0.0f);
    used.push_back(&c);
  }
  if (y.empty()) throw InputError("--data", {}, "has no admissible candidate with a conclusive verdict to fit on");
  DMatrixHandle raw_matrix = nullptr;
  check(XGDMatrixCreateFromMat(x.data(), y.size(), grasp::kFeatureCount, std::nanf(""), &raw_matrix));
  const std::unique_ptr<void, MatrixDeleter> matrix(raw_matrix);
  check(XGDMatrixSetFloatInfo(raw_matrix, "label", y.data(), y.size()));
  BoosterHandle raw_booster = nullptr;
  check(XGBoosterCreate(&raw_matrix, 1, &raw_booster));
  const std::unique_ptr<void, BoosterDeleter> booster(raw_booster);
  const std::pair<const char*, std::string> params[] = {
      {"objective", "binary:logistic"},
      {"tree_method", "exact"},
      {"nthread", "1"},
      {"max_depth", std::to_string(o.max_depth)},
      {"eta", exact(o.learning_rate)},
      {"subsample", exact(o.subsample)},
      {"colsample_bytree", exact(o.column_sample)},
      {"min_child_weight", exact(o.min_child_weight)},
      {"seed", std::to_string(o.seed)},
      {"verbosity", "0"},
  };
  for (const auto& [key, value] : params) check(XGBoosterSetParam(raw_booster, key, value.c_str()));
  for (std::size_t i = 0; i < o.rounds; ++i) check(XGBoosterUpdateOneIter(raw_booster, static_cast<int>(i), raw_matrix));
  bst_ulong length = 0;
  const char* buffer = nullptr;
  check(XGBoosterSaveModelToBuffer(raw_booster, R"({"format": "json"})", &length, &buffer));
  RankingFit fit{from_xgboost_json(io::Json::parse(std::string_view(buffer, length)), std::move(about)), y.size(), 0,
                 0.0};
  // the converted model's own predictions: the log loss also checks the conversion.
  for (std::size_t i = 0; i < used.size(); ++i) {
    const double p = std::clamp(fit.model.predict(used[i]->features), 1e-15, 1.0 - 1e-15);
    fit.successes += y[i] > 0.5f ? 1u : 0u;
    fit.log_loss -= y[i] > 0.5f ? std::log(p) : std::log(1.0 - p);
  }
  fit.log_loss /= static_cast<double>(used.size());
  return fit;
}

std::string labelled_candidates_to_csv(std::span<const LabelledCandidate> data) {
  std::string csv = header() + "\n";
  for (const LabelledCandidate& c : data) {
    csv += std::to_string(c.objects) + "," + std::to_string(c.scene) + "," + std::to_string(c.candidate) + "," +
           (c.admissible ? "1" : "0") + "," + std::string(physics::to_string(c.verdict));
    for (const double f : c.features) {
      csv += ',';
      csv += exact(f);
    }
    csv += '\n';
  }
  return csv;
}

std::vector<LabelledCandidate> parse_labelled_candidates_csv(std::string_view text, const std::string& source) {
  std::vector<LabelledCandidate> out;
  std::size_t pos = 0;
  std::size_t line_number = 0;
  const auto error = [&](const std::string& message) {
    return InputError(source, "line " + std::to_string(line_number), message);
  };
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (line_number == 1) {
      if (line != header()) throw error("expected the header \"" + header() + "\"");
      continue;
    }
    if (line.empty()) continue;
    std::vector<std::string_view> cells;
    for (std::size_t a = 0; a <= line.size();) {
      const std::size_t b = std::min(line.find(',', a), line.size());
      cells.push_back(line.substr(a, b - a));
      a = b + 1;
    }
    if (cells.size() != 5 + grasp::kFeatureCount) {
      throw error("expected " + std::to_string(5 + grasp::kFeatureCount) + " values, got " + std::to_string(cells.size()));
    }
    const auto number = [&](std::string_view cell, auto& value) {
      const auto [p, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
      if (ec != std::errc() || p != cell.data() + cell.size()) throw error("not a number: \"" + std::string(cell) + "\"");
    };
    LabelledCandidate c;
    number(cells[0], c.objects);
    number(cells[1], c.scene);
    number(cells[2], c.candidate);
    if (cells[3] != "0" && cells[3] != "1") throw error("admissible must be 0 or 1, got \"" + std::string(cells[3]) + "\"");
    c.admissible = cells[3] == "1";
    bool known = false;
    for (const auto v : {physics::Verdict::success, physics::Verdict::failure, physics::Verdict::inconclusive}) {
      if (physics::to_string(v) == cells[4]) {
        c.verdict = v;
        known = true;
      }
    }
    if (!known) throw error("unknown verdict \"" + std::string(cells[4]) + "\"");
    for (std::size_t k = 0; k < grasp::kFeatureCount; ++k) number(cells[5 + k], c.features[k]);
    out.push_back(c);
  }
  if (line_number == 0) throw error("is empty; expected the header \"" + header() + "\"");
  return out;
}

}  // namespace mog::experiments
