// Vectors written out in the tests: V(a, b) and V(a, b, c), also spelled V2, V3 and Vec2.
#pragma once

#include "stt/types.hpp"

namespace stt::test {

inline Vec V(double a, double b) {
  Vec v(2);
  v << a, b;
  return v;
}

inline Vec V(double a, double b, double c) {
  Vec v(3);
  v << a, b, c;
  return v;
}

inline Vec V2(double a, double b) { return V(a, b); }
inline Vec V3(double a, double b, double c) { return V(a, b, c); }
inline Vec Vec2(double a, double b) { return V(a, b); }

}  // namespace stt::test
