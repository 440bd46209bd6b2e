#pragma once
// Linear constraints of the form x_i = sigma x_j + c (sigma = +-1) and x_i = value, kept as a
// union-find whose links carry a sign and an offset: every variable is sigma x_root + offset,
// and a root is free or fixed. A cycle that closes with sigma = -1 (x = -x + c) fixes its root
// at c / 2 -- the point a rotation by a half or quarter turn leaves in place. Used to eliminate
// the seamless parameterization's hard constraints exactly (seamless_param.cpp).
#include <cmath>
#include <vector>

namespace isoquad::param {

class SignedUnion {
 public:
  explicit SignedUnion(size_t n) : parent_(n), sign_(n, 1), offset_(n, 0.0), fixed_(n, 0), value_(n, 0.0) {
    for (size_t i = 0; i < n; ++i) parent_[i] = i;
  }

  struct Term {
    size_t root;
    int sign;
    double offset;  // x = sign * x_root + offset
  };

  Term find(size_t i) {
    path_.clear();
    size_t r = i;
    while (parent_[r] != r) path_.push_back(r), r = parent_[r];
    for (size_t k = path_.size(); k-- > 0;) {  // nearest the root first
      const size_t p = path_[k], up = parent_[p];
      if (up == r) continue;
      // x_p = s_p x_up + o_p, x_up = s_up x_r + o_up
      offset_[p] = sign_[p] * offset_[up] + offset_[p];
      sign_[p] *= sign_[up];
      parent_[p] = r;
    }
    return i == r ? Term{r, 1, 0.0} : Term{r, sign_[i], offset_[i]};
  }

  bool isFixed(size_t i) { return fixed_[find(i).root]; }
  // The value of x_i when fixed.
  double value(size_t i) {
    const Term t = find(i);
    return t.sign * value_[t.root] + t.offset;
  }

  // x_i = sigma x_j + c. Returns the amount by which it contradicts earlier constraints
  // (0 when consistent; then it is recorded).
  double relate(size_t i, size_t j, int sigma, double c) {
    const Term a = find(i), b = find(j);
    // a.sign x_ra + a.offset = sigma (b.sign x_rb + b.offset) + c
    const int s = a.sign * sigma * b.sign;            // x_ra = s x_rb + o
    const double o = a.sign * (sigma * b.offset + c - a.offset);
    if (a.root != b.root) {
      if (fixed_[a.root] && fixed_[b.root]) return std::abs(value_[a.root] - (s * value_[b.root] + o));
      if (fixed_[a.root]) {  // hang rb below ra instead: x_rb = s (x_ra - o)
        parent_[b.root] = a.root, sign_[b.root] = s, offset_[b.root] = -s * o;
        return 0;
      }
      parent_[a.root] = b.root, sign_[a.root] = s, offset_[a.root] = o;
      return 0;
    }
    if (s == 1) return std::abs(o);  // x = x + o
    return fix(a.root, o / 2);       // x = -x + o
  }

  // x_i = value. Returns the contradiction as relate() does.
  double setValue(size_t i, double v) {
    const Term t = find(i);
    return fix(t.root, t.sign * (v - t.offset));
  }

 private:
  double fix(size_t root, double v) {
    if (fixed_[root]) return std::abs(value_[root] - v);
    fixed_[root] = 1, value_[root] = v;
    return 0;
  }

  std::vector<size_t> parent_;
  std::vector<int> sign_;
  std::vector<double> offset_;
  std::vector<char> fixed_;
  std::vector<double> value_;
  std::vector<size_t> path_;
};

}  // namespace isoquad::param
