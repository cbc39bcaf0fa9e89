// Points with step 1 run on them (default parameters): the input of most stage tests.
#pragma once

#include "sharplines/pipeline.hpp"

#include <utility>
#include <vector>

namespace sharplines::test {

struct WithStep1 {
  WorkingPoints points;
  Step1Result step1;
};

inline WithStep1 with_step1(WorkingPoints points) {
  WithStep1 c;
  c.points = std::move(points);
  c.step1 = run_step1(c.points, Params{});
  return c;
}

inline WithStep1 with_step1(const PointCloud& cloud) { return with_step1(WorkingPoints::from(cloud)); }

inline WithStep1 with_step1(std::vector<Eigen::Vector3f> p) {
  WorkingPoints w;
  w.p = std::move(p);
  return with_step1(std::move(w));
}

}  // namespace sharplines::test
