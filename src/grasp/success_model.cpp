#include "mog/grasp/success_model.hpp"

#include <cassert>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "mog/model/input_error.hpp"

namespace mog::grasp {

namespace {

constexpr std::string_view kHeader = "mog success model 1";

// splits the text into lines and lines into words, remembering line numbers.
class Lines {
 public:
  Lines(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  // the next line, without its end; false at the end of the text.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', pos_);
    line = text_.substr(pos_, end == std::string_view::npos ? std::string_view::npos : end - pos_);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++number_;
    return true;
  }
  std::string_view require(const char* what) {
    std::string_view line;
    if (!next(line)) throw error(std::string("ends before ") + what);
    return line;
  }
  [[nodiscard]] InputError error(const std::string& message) const {
    return {source_, "line " + std::to_string(number_), message};
  }

 private:
  std::string_view text_;
  std::string source_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

template <typename T>
T number(std::string_view word, const Lines& lines) {
  T value{};
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size()) {
    throw lines.error("expected a number, got \"" + std::string(word) + "\"");
  }
  return value;
}

double logistic(double margin) { return 1.0 / (1.0 + std::exp(-margin)); }

// the features as the trees compare them: in float, as XGBoost does.
void to_float(const CandidateFeatures& f, std::span<float> x) {
  for (std::size_t i = 0; i < kFeatureCount; ++i) x[i] = static_cast<float>(f[i]);
}

template <typename T>
std::string exact(T v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

}  // namespace

SuccessModel::SuccessModel(std::string about, double base_margin, std::vector<Tree> trees)
    : about_(std::move(about)), base_margin_(base_margin), trees_(std::move(trees)) {
  if (!std::isfinite(base_margin_)) throw std::invalid_argument("SuccessModel: the base margin must be finite");
  for (const Tree& t : trees_) {
    if (t.empty()) throw std::invalid_argument("SuccessModel: a tree has no nodes");
    const auto n = static_cast<std::int32_t>(t.size());
    for (std::int32_t i = 0; i < n; ++i) {
      const Node& node = t[static_cast<std::size_t>(i)];
      if (node.feature == -1) {
        if (!std::isfinite(node.value)) throw std::invalid_argument("SuccessModel: a leaf value is not finite");
        continue;
      }
      const bool ok = node.feature >= 0 && node.feature < static_cast<std::int32_t>(kFeatureCount) &&
                      node.yes > i && node.yes < n && node.no > i && node.no < n && !std::isnan(node.threshold);
      if (!ok) throw std::invalid_argument("SuccessModel: node " + std::to_string(i) + " is not a valid split");
    }
  }
  forest_ = FlatForest(trees_);
}

SuccessModel SuccessModel::parse(std::string_view text, const std::string& source) {
  Lines lines(text, source);
  if (lines.require("the header") != kHeader) {
    throw lines.error("not a mog success model (expected \"" + std::string(kHeader) + "\")");
  }
  std::string_view line = lines.require("\"about\"");
  if (line.substr(0, 6) != "about ") throw lines.error("expected \"about TEXT\"");
  std::string about(line.substr(6));
  const std::vector<std::string_view> names = words(lines.require("the feature names"));
  if (names.size() != kFeatureCount + 1 || names[0] != "features" ||
      !std::equal(kFeatureNames.begin(), kFeatureNames.end(), names.begin() + 1)) {
    std::string expected;
    for (const std::string_view n : kFeatureNames) {
      expected += ' ';
      expected += n;
    }
    throw lines.error("the model reads other features than this mog computes (expected \"features" + expected + "\")");
  }
  std::vector<std::string_view> w = words(lines.require("the base margin"));
  if (w.size() != 2 || w[0] != "base_margin") throw lines.error("expected \"base_margin NUMBER\"");
  const double base = number<double>(w[1], lines);
  std::vector<Tree> trees;
  while (lines.next(line)) {
    w = words(line);
    if (w.empty()) continue;
    if (w.size() != 2 || w[0] != "tree") throw lines.error("expected \"tree NODES\"");
    const auto count = number<std::size_t>(w[1], lines);
    if (count == 0 || count > 1000000) throw lines.error("a tree needs 1 to 1000000 nodes");
    Tree t(count);
    for (Node& node : t) {
      w = words(lines.require("a tree's nodes"));
      if (w.size() == 2 && w[0] == "leaf") {
        node.value = number<float>(w[1], lines);
      } else if (w.size() == 5 && w[0] == "split") {
        node.feature = number<std::int32_t>(w[1], lines);
        node.threshold = number<float>(w[2], lines);
        node.yes = number<std::int32_t>(w[3], lines);
        node.no = number<std::int32_t>(w[4], lines);
      } else {
        throw lines.error("expected \"split FEATURE THRESHOLD YES NO\" or \"leaf VALUE\"");
      }
    }
    trees.push_back(std::move(t));
  }
  try {
    return {std::move(about), base, std::move(trees)};
  } catch (const std::invalid_argument& e) {
    throw InputError(source, {}, e.what());
  }
}

std::string SuccessModel::to_text() const {
  std::string s(kHeader);
  const auto line = [&s](std::initializer_list<std::string_view> words) {
    s += '\n';
    for (std::size_t i = 0; i < words.size(); ++i) {
      if (i > 0) s += ' ';
      s += words.begin()[i];
    }
  };
  line({"about", about_});
  s += "\nfeatures";
  for (const std::string_view n : kFeatureNames) {
    s += ' ';
    s += n;
  }
  line({"base_margin", exact(base_margin_)});
  for (const Tree& t : trees_) {
    line({"tree", std::to_string(t.size())});
    for (const Node& n : t) {
      if (n.feature == -1) {
        line({"leaf", exact(n.value)});
      } else {
        line({"split", std::to_string(n.feature), exact(n.threshold), std::to_string(n.yes), std::to_string(n.no)});
      }
    }
  }
  s += '\n';
  return s;
}

double SuccessModel::margin(const CandidateFeatures& f) const {
  std::array<float, kFeatureCount> x{};
  to_float(f, x);
  return forest_.sum(x, base_margin_);
}

double SuccessModel::predict(const CandidateFeatures& f) const { return logistic(margin(f)); }

void SuccessModel::predict(std::span<const CandidateFeatures> f, std::span<double> out) const {
  assert(out.size() == f.size());
  std::vector<float> x(f.size() * kFeatureCount);
  for (std::size_t j = 0; j < f.size(); ++j) to_float(f[j], std::span(x).subspan(j * kFeatureCount, kFeatureCount));
  forest_.sums(x, kFeatureCount, base_margin_, out);
  for (double& p : out) p = logistic(p);
}

const SuccessModel& builtin_success_model() {
  static const SuccessModel model = SuccessModel::parse(builtin_success_model_text(), "<built-in success model>");
  return model;
}

}  // namespace mog::grasp
