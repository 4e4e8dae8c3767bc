#include "recognition/svm/libsvm_text_check.hpp"

#include <charconv>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace kinsim::recognition {
namespace {

constexpr long long kMaxClasses = 4096;

[[noreturn]] void fail(std::size_t line, const std::string& what) {
  throw std::runtime_error("libsvm section, line " + std::to_string(line) + ": " + what);
}

bool number(const std::string& word, double& v) {
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, v);
  return ec == std::errc() && ptr == end;
}

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

/// `n` numbers after the keyword, else an error naming it.
std::vector<double> numbers(const std::vector<std::string>& w, std::size_t n, std::size_t line) {
  if (w.size() != n + 1) {
    fail(line, "'" + w[0] + "' needs " + std::to_string(n) + " values, has " +
                   std::to_string(w.size() - 1));
  }
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!number(w[i + 1], out[i])) fail(line, "bad number '" + w[i + 1].substr(0, 32) + "'");
  }
  return out;
}

/// One support vector: nr_class - 1 coefficients, then ascending index:value pairs in 1..dims.
void check_vector(const std::string& line, std::size_t coefficients, std::size_t dims,
                  std::size_t line_no) {
  const std::vector<std::string> w = words_of(line);
  if (w.size() < coefficients) fail(line_no, "support vector without its coefficients");
  double v = 0;
  for (std::size_t i = 0; i < coefficients; ++i) {
    if (!number(w[i], v)) fail(line_no, "bad coefficient '" + w[i].substr(0, 32) + "'");
  }
  long long previous = 0;
  for (std::size_t i = coefficients; i < w.size(); ++i) {
    const std::size_t colon = w[i].find(':');
    long long index = 0;
    const char* end = w[i].data() + (colon == std::string::npos ? 0 : colon);
    const auto [ptr, ec] = std::from_chars(w[i].data(), end, index);
    if (colon == std::string::npos || ec != std::errc() || ptr != end ||
        !number(w[i].substr(colon + 1), v)) {
      fail(line_no, "bad feature '" + w[i].substr(0, 32) + "'");
    }
    if (index <= previous || index > static_cast<long long>(dims)) {
      fail(line_no, "feature index " + std::to_string(index) + " out of order or past " +
                        std::to_string(dims));
    }
    previous = index;
  }
}

}  // namespace

void check_libsvm_text(const std::string& text, std::size_t dims) {
  std::istringstream in(text);
  std::string line;
  std::size_t line_no = 0;
  std::map<std::string, std::vector<double>> values;
  long long classes = 0, total = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::vector<std::string> w = words_of(line);
    if (w.empty()) fail(line_no, "empty line in the header");
    const std::string& key = w[0];
    if (key == "SV") break;
    if (key == "svm_type" || key == "kernel_type") {
      if (w.size() != 2) fail(line_no, "'" + key + "' needs one value");
      if (w[1] != (key == "svm_type" ? "c_svc" : "rbf")) {
        fail(line_no, key + " '" + w[1].substr(0, 32) + "' (a kinsim model is an RBF c_svc)");
      }
    } else if (key == "gamma" || key == "nr_class" || key == "total_sv") {
      const double v = numbers(w, 1, line_no)[0];
      if (key == "nr_class") {
        if (!(v >= 2 && v <= kMaxClasses)) fail(line_no, "nr_class must be in 2..4096");
        classes = static_cast<long long>(v);
      } else if (key == "total_sv") {
        if (!(v >= 1 && v <= 1e9)) fail(line_no, "total_sv must be in 1..1e9");
        total = static_cast<long long>(v);
      }
    } else if (key == "rho" || key == "label" || key == "probA" || key == "probB" ||
               key == "nr_sv") {
      if (classes == 0) fail(line_no, "'" + key + "' before nr_class");
      const std::size_t pairs = static_cast<std::size_t>(classes * (classes - 1) / 2);
      const bool per_class = key == "label" || key == "nr_sv";
      values[key] = numbers(w, per_class ? static_cast<std::size_t>(classes) : pairs, line_no);
    } else {
      fail(line_no, "unknown header line '" + key.substr(0, 32) + "'");
    }
  }
  if (line != "SV" && words_of(line) != std::vector<std::string>{"SV"}) {
    fail(line_no, "the header does not end in 'SV'");
  }
  if (classes == 0 || total == 0 || !values.count("rho") || !values.count("label") ||
      !values.count("nr_sv")) {
    fail(line_no, "the header lacks nr_class, total_sv, rho, label or nr_sv");
  }
  double sum = 0;
  for (double n : values["nr_sv"]) {
    if (!(n >= 0)) fail(line_no, "negative nr_sv");
    sum += n;
  }
  if (sum != static_cast<double>(total)) fail(line_no, "nr_sv does not add up to total_sv");
  // Each support vector takes a line of at least two characters.
  if (static_cast<double>(total) * 2 > static_cast<double>(text.size())) {
    fail(line_no, "total_sv is more than the section can hold");
  }
  for (long long s = 0; s < total; ++s) {
    if (!std::getline(in, line)) fail(line_no, "support vectors end before total_sv");
    check_vector(line, static_cast<std::size_t>(classes - 1), dims, ++line_no);
  }
}

}  // namespace kinsim::recognition
