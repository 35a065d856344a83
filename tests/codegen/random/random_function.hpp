// One entry of the random corpus's registry: a random function, its kink-probe copy and its generated tangent.
#pragma once

#include <vector>

struct RandomFunction {
  const char* name;
  int nx;           // size of x
  int ny;           // size of y
  int source_line;  // line of its definition in the generated corpus
  void (*original)(const double* x, double* y);
  void (*probe)(const double* x, double* y);  // the same function, recording its kinks (kink_probe.hpp)
  void (*tangent)(const double* x, const double* xd, double* y, double* yd, int nbdirs);
};

// Every function of the corpus, in order (random_parts.cpp, written by the generator).
const std::vector<RandomFunction>& random_functions();
