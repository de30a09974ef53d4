// The batch kernels for one vector width, written once against a lane type L (included by
// simd.cpp inside each instruction set's target region, in its own namespace, so every copy
// is compiled for its instruction set and nothing leaks into code that runs on any CPU).
//
// L provides: kWidth, V, set1, load, store, add, sub, mul, div, sqrt, lessThan (all-ones
// mask where true), bitAnd, bitOr, bitAndNot (¬a ∧ b). Each kernel performs its scalar
// formula's operations lane-wise in the scalar order; see simd.hpp.

// CubicSpline::gradFactor: s < 1: σ (−12 + 9 s) / h²;  1 ≤ s < 2: σ (−3 (2 − s)²) / (h r);  s ≥ 2: 0.
inline void cubicSplineGradFactors(const double* r2, double* r, double* F, std::size_t n, double invH, double sigma) {
  const V vInvH = L::set1(invH), vSigma = L::set1(sigma);
  const V one = L::set1(1.0), two = L::set1(2.0);
  const V minus3 = L::set1(-3.0), minus12 = L::set1(-12.0), nine = L::set1(9.0);
  for (std::size_t k = 0; k < n; k += L::kWidth) {
    const V vr = L::sqrt(L::load(r2 + k));
    const V s = L::mul(vr, vInvH);
    const V a = L::sub(two, s);
    const V inner = L::mul(L::mul(L::mul(vSigma, L::add(minus12, L::mul(nine, s))), vInvH), vInvH);
    const V outer = L::div(L::mul(L::mul(vSigma, L::mul(L::mul(minus3, a), a)), vInvH), vr);
    const V below1 = L::lessThan(s, one), below2 = L::lessThan(s, two);
    const V f = L::bitAnd(below2, L::bitOr(L::bitAnd(below1, inner), L::bitAndNot(below1, outer)));
    L::store(r + k, vr);
    L::store(F + k, f);
  }
}

// P(2 r/H − 1)/r with P(u) = even(u²) + u odd(u²), 26 coefficients, Horner from the top.
inline void polynomialShapeOverDistance(const double* r2, double* r, double* f, std::size_t n, double inverseRange,
                                        const double* c) {
  const V vInv = L::set1(inverseRange), two = L::set1(2.0), one = L::set1(1.0);
  for (std::size_t k = 0; k < n; k += L::kWidth) {
    const V vr = L::sqrt(L::load(r2 + k));
    const V u = L::sub(L::mul(two, L::mul(vr, vInv)), one);
    const V u2 = L::mul(u, u);
    V even = L::set1(c[24]), odd = L::set1(c[25]);
    for (int j = 22; j >= 0; j -= 2) {
      even = L::add(L::mul(even, u2), L::set1(c[j]));
      odd = L::add(L::mul(odd, u2), L::set1(c[j + 1]));
    }
    L::store(r + k, vr);
    L::store(f + k, L::div(L::add(even, L::mul(u, odd)), vr));
  }
}
