// student_t P DF...: the P quantile of Student's t distribution with DF degrees of freedom (a real
// number > 0), one line per DF, by Boost.Math as crush-post batch takes its 95 % intervals
// (P = 0.975). For the scripts in bench/ (rotor_product.sh).
#include <boost/math/distributions/students_t.hpp>

#include <cstdio>
#include <exception>
#include <string>

#include "model/arguments.h"

int main(int argc, char **argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: student_t P DF...\n");
    return 2;
  }
  try {
    using crush::args::Range;
    const double p = crush::args::real("P", argv[1], Range::open(0.0, 1.0));
    for (int i = 2; i < argc; ++i) {
      const double df = crush::args::real("DF", argv[i], Range::above(0.0));
      std::printf("%.17g\n", boost::math::quantile(boost::math::students_t(df), p));
    }
  } catch (const std::exception &e) {
    std::fprintf(stderr, "student_t: %s\n", e.what());
    return 1;
  }
  return 0;
}
