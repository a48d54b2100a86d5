// Plain-text QP files (docs/qp.md, "Problem files"):
//
//   pushbench_qp 1
//   n <n> m_eq <m_eq> m_in <m_in>
//   H     <n*n numbers, row-major>
//   c     <n numbers>
//   A_eq  <m_eq*n numbers, row-major>
//   b_eq  <m_eq numbers>
//   A_in  <m_in*n numbers, row-major>
//   b_in  <m_in numbers>
//   end
//
// Tokens are separated by any white space; '#' starts a comment to the end of
// the line. Numbers are written with %.17g, so a save/load round trip is exact.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "pushbench/qp/qp.hpp"

namespace pb::qp {

namespace {

struct Token {
  std::string text;
  int line;
};

class Reader {
 public:
  Reader(std::istream& in, const std::string& source) : source_(source) {
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      std::istringstream words(line);
      std::string w;
      while (words >> w) tokens_.push_back({w, number});
    }
  }

  [[noreturn]] void fail(const std::string& problem) const {
    const std::string place =
        pos_ < tokens_.size() ? "line " + std::to_string(tokens_[pos_].line)
                              : std::string("end of input");
    throw QpError(source_ + ": " + place + ": " + problem);
  }

  // The next token must be `expected`; `problem` otherwise (reported at it).
  void expect(const char* expected, const char* problem) {
    if (pos_ >= tokens_.size() || tokens_[pos_].text != expected) fail(problem);
    ++pos_;
  }

  void keyword(const char* kw) {
    if (pos_ >= tokens_.size() || tokens_[pos_].text != kw)
      fail(std::string("expected '") + kw + "'" +
           (pos_ < tokens_.size() ? ", found '" + tokens_[pos_].text + "'" : std::string()));
    ++pos_;
  }

  double number(const char* section) {
    if (pos_ >= tokens_.size()) fail(std::string("too few numbers in ") + section);
    const std::string& t = tokens_[pos_].text;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0') fail("'" + t + "' is not a number (in " + section + ")");
    ++pos_;
    return v;
  }

  int size(const char* name) {
    keyword(name);
    if (pos_ >= tokens_.size()) fail(std::string("expected the value of ") + name);
    const std::string& t = tokens_[pos_].text;
    char* end = nullptr;
    const long v = std::strtol(t.c_str(), &end, 10);
    if (end == t.c_str() || *end != '\0' || v < 0 || v > 100000)
      fail(std::string("bad ") + name + " '" + t + "'");
    ++pos_;
    return static_cast<int>(v);
  }

  void matrix(const char* name, Eigen::MatrixXd& M) {
    keyword(name);
    for (Eigen::Index i = 0; i < M.rows(); ++i)
      for (Eigen::Index j = 0; j < M.cols(); ++j) M(i, j) = number(name);
  }

  void vector(const char* name, Eigen::VectorXd& v) {
    keyword(name);
    for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = number(name);
  }

  bool atEnd() const { return pos_ >= tokens_.size(); }

 private:
  std::string source_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

void writeNumber(std::ostream& out, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  out << buf;
}

void writeMatrix(std::ostream& out, const char* name, const Eigen::MatrixXd& M) {
  out << name << '\n';
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      if (j) out << ' ';
      writeNumber(out, M(i, j));
    }
    out << '\n';
  }
}

void writeVector(std::ostream& out, const char* name, const Eigen::VectorXd& v) {
  out << name << '\n';
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) out << ' ';
    writeNumber(out, v[i]);
  }
  out << '\n';
}

}  // namespace

void writeProblem(std::ostream& out, const Problem& p) {
  const Eigen::Index n = p.c.size();
  if (p.H.rows() != n || p.H.cols() != n || p.A_eq.rows() != p.b_eq.size() ||
      p.A_in.rows() != p.b_in.size() || (p.A_eq.rows() > 0 && p.A_eq.cols() != n) ||
      (p.A_in.rows() > 0 && p.A_in.cols() != n))
    throw QpError("problem_io.cpp: writeProblem: inconsistent problem sizes");
  out << "pushbench_qp 1\n";
  out << "n " << n << " m_eq " << p.b_eq.size() << " m_in " << p.b_in.size() << '\n';
  writeMatrix(out, "H", p.H);
  writeVector(out, "c", p.c);
  writeMatrix(out, "A_eq", p.A_eq);
  writeVector(out, "b_eq", p.b_eq);
  writeMatrix(out, "A_in", p.A_in);
  writeVector(out, "b_in", p.b_in);
  out << "end\n";
}

Problem readProblem(std::istream& in, const std::string& source) {
  Reader r(in, source);
  r.keyword("pushbench_qp");
  r.expect("1", "unsupported format version (expected 1)");
  const int n = r.size("n");
  const int m_eq = r.size("m_eq");
  const int m_in = r.size("m_in");
  Problem p;
  p.resize(n, m_eq, m_in);
  r.matrix("H", p.H);
  r.vector("c", p.c);
  r.matrix("A_eq", p.A_eq);
  r.vector("b_eq", p.b_eq);
  r.matrix("A_in", p.A_in);
  r.vector("b_in", p.b_in);
  r.keyword("end");
  if (!r.atEnd()) r.fail("unexpected text after 'end'");
  return p;
}

void saveProblem(const std::string& path, const Problem& p) {
  std::ofstream out(path);
  if (!out) throw QpError(path + ": open: cannot write file");
  writeProblem(out, p);
  out.flush();
  if (!out) throw QpError(path + ": write: I/O error");
}

Problem loadProblem(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw QpError(path + ": open: cannot read file");
  return readProblem(in, path);
}

}  // namespace pb::qp
